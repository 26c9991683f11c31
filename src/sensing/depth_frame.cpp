// Rendering a pile's depth image through the GL renderer, and turning it into a cloud and normals.
#include "pinch/sensing/depth_frame.h"

#include <algorithm>
#include <cmath>

#include "pinch/render/draw_list.h"
#include "pinch/render/gl_context.h"
#include "pinch/render/renderer.h"

namespace pinch::sensing {

int DepthFrame::valid_pixels() const {
  return static_cast<int>(std::count_if(depth_mm.begin(), depth_mm.end(), [](float d) { return d > 0; }));
}

namespace {

void add_instance(render::MeshBatch& b, const Eigen::Matrix4f& pose) {
  b.instance_poses.push_back(pose);
  b.instance_colours.push_back(Eigen::Vector4f(1, 1, 1, 1));
}

// the ground as a square far wider than any view of it, and each bin wall as a scaled unit cube
render::DrawList depth_scene(const SensedScene& scene, double ground_half_size) {
  render::DrawList list;
  render::MeshBatch part = render::mesh_batch(*scene.part);
  for (const auto& T : scene.world_T_parts) add_instance(part, T.matrix().cast<float>());
  list.meshes.push_back(std::move(part));
  render::MeshBatch boxes = render::unit_cube();
  Eigen::Matrix4f ground = Eigen::Matrix4f::Identity();
  ground.diagonal() << float(2 * ground_half_size), float(2 * ground_half_size), 1.0f, 1.0f;
  ground(2, 3) = -0.5f;  // its top face is the plane z = 0
  if (scene.ground) add_instance(boxes, ground);
  if (scene.walls.present) {
    const double h = scene.walls.half_width, t = kRenderedWallThickness, z = scene.walls.height;
    for (int side = 0; side < 4; ++side) {
      const bool along_x = side < 2;
      const double sign = side % 2 ? -1.0 : 1.0;
      Eigen::Matrix4f w = Eigen::Matrix4f::Identity();
      w.diagonal() << float(along_x ? 2 * (h + t) : t), float(along_x ? t : 2 * (h + t)), float(z), 1.0f;
      w.block<3, 1>(0, 3) = Eigen::Vector3f(float(along_x ? 0 : sign * (h + t / 2)), float(along_x ? sign * (h + t / 2) : 0), float(z / 2));
      add_instance(boxes, w);
    }
  }
  list.meshes.push_back(std::move(boxes));
  return list;
}

}  // namespace

DepthRenderer::DepthRenderer(int width, int height)
    : context_(render::make_osmesa_context(width, height)), renderer_(std::make_unique<render::Renderer>(*context_)) {}

DepthRenderer::~DepthRenderer() = default;

DepthFrame DepthRenderer::render(const DepthCamera& camera, const SensedScene& scene) {
  if (camera.width != context_->width() || camera.height != context_->height())
    throw std::logic_error("DepthRenderer::render: the camera's size is not the renderer's");
  const render::DrawList list = depth_scene(scene, 4 * camera.far_mm);
  const std::vector<float> window = renderer_->read_depth(list, camera.projection() * camera.view());
  DepthFrame frame{camera.width, camera.height, std::vector<float>(window.size(), 0.0f)};
  const double n = camera.near_mm, f = camera.far_mm;
  for (std::size_t i = 0; i < window.size(); ++i) {
    if (window[i] >= 1.0f) continue;  // nothing drawn: beyond the range, no return
    const double z_ndc = 2.0 * window[i] - 1.0;
    frame.depth_mm[i] = static_cast<float>(2.0 * f * n / ((f + n) - z_ndc * (f - n)));
  }
  return frame;
}

std::vector<Eigen::Vector3d> point_cloud(const DepthFrame& frame, const DepthCamera& camera) {
  std::vector<Eigen::Vector3d> cloud;
  cloud.reserve(frame.depth_mm.size() / 2);
  for (int v = 0; v < frame.height; ++v)
    for (int u = 0; u < frame.width; ++u)
      if (const float z = frame.at(u, v); z > 0) cloud.push_back(camera.back_project(u, v, z));
  return cloud;
}

std::vector<Eigen::Vector3f> depth_normals(const DepthFrame& frame, const DepthCamera& camera, double max_jump_mm) {
  std::vector<Eigen::Vector3f> normals(frame.depth_mm.size(), Eigen::Vector3f::Zero());
  auto point = [&](int u, int v) { return camera.back_project(u, v, frame.at(u, v)); };
  const Eigen::Vector3d eye = camera.world_T_camera.translation();
  for (int v = 1; v + 1 < frame.height; ++v)
    for (int u = 1; u + 1 < frame.width; ++u) {
      const float z = frame.at(u, v), l = frame.at(u - 1, v), r = frame.at(u + 1, v), t = frame.at(u, v - 1), b = frame.at(u, v + 1);
      if (z <= 0 || l <= 0 || r <= 0 || t <= 0 || b <= 0) continue;
      if (std::max({std::abs(l - z), std::abs(r - z), std::abs(t - z), std::abs(b - z)}) > max_jump_mm) continue;
      Eigen::Vector3d n = (point(u + 1, v) - point(u - 1, v)).cross(point(u, v + 1) - point(u, v - 1));
      if (n.norm() <= 0) continue;
      n.normalize();
      if (n.dot(eye - point(u, v)) < 0) n = -n;  // towards the camera
      normals[static_cast<std::size_t>(v) * frame.width + u] = n.cast<float>();
    }
  return normals;
}

}  // namespace pinch::sensing
