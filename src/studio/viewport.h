// The studio's viewport: the renderer, the orbit camera and the draw-list cache over a session's scene, drawn thinned
// while the view moves and from a kept image at rest.
#pragma once
#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include "orbit_camera.h"
#include "pinch/render/renderer.h"
#include "session.h"

namespace pinch::studio {

/// The default panel layout (pixels): one source for where the panels open and for the free viewport Fit frames.
constexpr float kMenuHeight = 28, kStatusHeight = 28, kLeftPanelsRight = 316, kRightPanelWidth = 320;

class Viewport {
 public:
  Viewport(render::GlContext& context, int width, int height) : renderer_(context), width_(width), height_(height) {}
  OrbitCamera camera;

  void resize(int width, int height) { width_ = width, height_ = height; }
  int width() const { return width_; }
  int height() const { return height_; }
  /// Turns the camera to the request's direction, if any, then frames the part of `doc` at its poses inside the free
  /// viewport.
  void fit(const Document& doc, const FitRequest& request);
  /// The area the default panels leave (pixels from the top left).
  Eigen::AlignedBox2d free_viewport() const;
  /// Where a world point shows, pixels from the top left.
  Eigen::Vector2d project(const Eigen::Vector3d& world) const;
  /// The world ray under a pixel (origin, unit direction).
  std::pair<Eigen::Vector3d, Eigen::Vector3d> ray(double x, double y) const { return camera.ray(x, y, width_, height_); }
  /// The skeleton node within 8 px of a pixel, as the last frame drew the nodes, or -1.
  int node_under(const std::vector<Eigen::Vector3d>& nodes, double x, double y) const;
  /// Draws the session's scene: its draw list rebuilt when the session or the skeleton changed since the last frame
  /// (a failed build goes to the session's status line), then drawn.
  void draw(Session& session);
  /// Line glyphs the last frame drew: all of them while the view rests, at most render::kGlyphsWhileMoving while
  /// it moves.
  std::size_t drawn_glyphs() const { return drawn_glyphs_; }
  /// The framebuffer with the UI, after ImGui has drawn into it.
  render::Image screenshot() const { return renderer_.read_pixels(); }
  /// Blocks until the frame is drawn (a window's swap does this; headless timing needs it).
  void finish() const { renderer_.finish(); }

 private:
  void rebuild(Session& session);
  /// The pile view: the pile rated with {G}, a pick's frame being played, or what a depth camera saw.
  render::DrawList pile_list(const Session& session) const;
  void draw_list(bool rebuilt);
  render::Renderer renderer_;
  render::DrawList list_;
  std::optional<render::DrawList> moving_list_;  ///< list_ with its line glyphs thinned, drawn while the view moves
  std::optional<render::Camera> last_camera_;     ///< the previous frame's: a different one means the view moves
  std::size_t drawn_glyphs_ = 0;
  const render::DrawList* last_shown_ = nullptr;  ///< the list the last frame drew
  bool kept_fresh_ = false;                       ///< the renderer's kept image shows last_shown_ as it is
  int width_, height_;
  int built_view_revision_ = -1, built_editor_revision_ = -1;
};

}  // namespace pinch::studio
