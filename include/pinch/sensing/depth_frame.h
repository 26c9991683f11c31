// What the depth camera sees of a pile: a depth image rendered through the GL renderer (OSMesa), and its cloud.
#pragma once
#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include "pinch/core/mesh.h"
#include "pinch/core/pile.h"
#include "pinch/sensing/depth_camera.h"

namespace pinch::render {
class GlContext;
class Renderer;
}  // namespace pinch::render

namespace pinch::sensing {

/// Depth along the optical axis in mm, row-major from the top-left pixel; 0 where the sensor returns nothing.
struct DepthFrame {
  int width = 0, height = 0;
  std::vector<float> depth_mm;
  float at(int u, int v) const { return depth_mm[static_cast<std::size_t>(v) * width + u]; }
  float& at(int u, int v) { return depth_mm[static_cast<std::size_t>(v) * width + u]; }
  int valid_pixels() const;
};

/// Everything the camera can see: copies of one part at world poses, the ground (z = 0) and the optional bin walls.
struct SensedScene {
  const core::Mesh* part = nullptr;
  std::vector<Eigen::Isometry3d> world_T_parts;
  core::BinWalls walls;
  bool ground = true;  ///< false: the parts alone (what a part would cover with nothing in the way)
};

/// Wall thickness of the rendered bin (mm), outside its inner half width.
inline constexpr double kRenderedWallThickness = 10.0;

/// An off-screen GL context of one camera's size and a renderer on it, kept for many frames.
class DepthRenderer {
 public:
  DepthRenderer(int width, int height);
  ~DepthRenderer();
  DepthRenderer(const DepthRenderer&) = delete;
  DepthRenderer& operator=(const DepthRenderer&) = delete;
  /// The ideal (noise-free) depth image of the scene from `camera` (whose size must be the renderer's).
  DepthFrame render(const DepthCamera& camera, const SensedScene& scene);

 private:
  std::unique_ptr<render::GlContext> context_;
  std::unique_ptr<render::Renderer> renderer_;
};

/// One world point (mm) per valid pixel, in row-major pixel order.
std::vector<Eigen::Vector3d> point_cloud(const DepthFrame& frame, const DepthCamera& camera);

/// Per-pixel unit normals (world frame) from the depth image's central differences; zero where a neighbour is
/// missing or the depth jumps by more than `max_jump_mm` (an edge between surfaces).
std::vector<Eigen::Vector3f> depth_normals(const DepthFrame& frame, const DepthCamera& camera, double max_jump_mm = 5.0);

}  // namespace pinch::sensing
