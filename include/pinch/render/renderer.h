// Draws a DrawList into the current GL context (OpenGL 3.3 core, GLSL from shaders/) and reads the pixels back.
#pragma once
#include <memory>

#include "pinch/render/draw_list.h"
#include "pinch/render/gl_context.h"
#include "pinch/render/image.h"

namespace pinch::render {

/// The overhead light's shadow: its map's size in texels, its soft edge's radius as a share of the map's width,
/// and how much a full shadow darkens (0.45: to 55 %).
constexpr int kShadowMapSize = 1024;
constexpr float kShadowSoftness = 0.005f;
constexpr float kShadowStrength = 0.45f;

class Renderer {
 public:
  /// kFull: multisampled (4 samples where the context offers them) and with the overhead light's soft shadows on
  /// the batches that receive them; kFast: neither, for the studio's frames while the view moves.
  enum class Quality { kFast, kFull };
  /// Loads GL through the context's get-proc-address and compiles the shaders. Throws std::runtime_error.
  explicit Renderer(GlContext& context);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;
  /// Draws into the default framebuffer of the context's size: opaque meshes, lines, transparent meshes (no
  /// depth writes), then labels and the overlay. Returns once the commands are queued: read_pixels, finish or a
  /// window's buffer swap waits for them.
  void draw(const DrawList& list, Quality quality = Quality::kFull);
  /// The same image (full quality) through an off-screen framebuffer kept between calls, then copied to the default one; with
  /// `redraw` false only the copy is made. A studio whose scene did not change draws just its UI over it, so a
  /// resting view of 140,000 glyphs costs a copy, not a redraw.
  void draw_kept(const DrawList& list, bool redraw);
  /// The framebuffer as RGBA8, top row first.
  Image read_pixels() const;
  /// A depth camera's frame: every opaque mesh of `list` drawn depth-only into the default framebuffer with
  /// `view_projection` (world frame, mm, to clip space), no anti-aliasing (a depth sample is one surface, never a
  /// blend of two), read back as the window depth in [0, 1] per pixel, top row first; 1 where nothing was drawn.
  std::vector<float> read_depth(const DrawList& list, const Eigen::Matrix4d& view_projection);
  /// Waits until the GPU (llvmpipe) has finished every command so far: the end of a frame, for timing.
  void finish() const;
  /// Where a world point lands, in pixels from the top left (for labels and tests).
  static Eigen::Vector2d project(const DrawList& list, const Eigen::Vector3d& world, int width, int height);

 private:
  struct Gl;
  std::unique_ptr<Gl> gl_;
  GlContext& context_;
};

}  // namespace pinch::render
