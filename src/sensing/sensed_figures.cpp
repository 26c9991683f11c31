// Draw lists of the sensed pile's figures, and their headless rendering.
#include "pinch/sensing/sensed_figures.h"

#include <algorithm>

#include "pinch/render/colour_map.h"
#include "pinch/render/gl_context.h"
#include "pinch/render/image.h"
#include "pinch/render/renderer.h"

namespace pinch::sensing {

namespace {

render::MeshBatch ground(double half) {
  render::MeshBatch g = render::unit_cube();
  Eigen::Matrix4f T = Eigen::Matrix4f::Identity();
  T.diagonal() << float(2 * half), float(2 * half), 1.0f, 1.0f;
  T(2, 3) = -0.5f;
  g.instance_poses.push_back(T);
  g.instance_colours.push_back({0.93f, 0.93f, 0.95f, 1.0f});
  g.casts_shadow = false, g.receives_shadow = true;
  return g;
}

}  // namespace

render::Camera pile_view(const core::Mesh& part, const core::Pile& pile) {
  Eigen::AlignedBox3d box;
  const core::Bounds b = core::bounds(part);
  for (const auto& T : pile.poses) box.extend(T * b.min).extend(T * b.max);
  if (box.isEmpty()) box.extend(Eigen::Vector3d::Zero());
  const double r = std::max(50.0, 0.5 * box.diagonal().norm());
  render::Camera c;
  c.target = box.center();
  c.eye = c.target + Eigen::Vector3d(0.0, -2.0, 2.4) * r;
  return c;
}

render::DrawList overlay_draw_list(const core::Mesh& part, const core::Pile& truth, const SensedPile& s) {
  render::DrawList list;
  list.camera = pile_view(part, truth);
  render::MeshBatch parts = render::mesh_batch(part), estimates = render::mesh_batch(part);
  for (const auto& T : truth.poses) {
    parts.instance_poses.push_back(T.matrix().cast<float>());
    parts.instance_colours.push_back({render::colours::kPart.x(), render::colours::kPart.y(), render::colours::kPart.z(), 1.0f});
  }
  for (std::size_t k = 0; k < s.estimated.poses.size(); ++k) {
    const int t = s.truth_of[k];
    const bool good = t >= 0 && s.truth[t].error.translation_mm < 2.0 && s.truth[t].error.rotation_deg < 2.0;
    // a hair larger than the part, so the estimate's faces are not hidden by the true ones where they coincide
    const Eigen::Vector3d c = 0.5 * (core::bounds(part).min + core::bounds(part).max);
    const Eigen::Affine3d grown = s.estimated.poses[k] * Eigen::Translation3d(c) * Eigen::Scaling(1.01) * Eigen::Translation3d(-c);
    estimates.instance_poses.push_back(grown.matrix().cast<float>());
    estimates.instance_colours.push_back(t < 0 ? kEstimateFalse : good ? kEstimateGood : kEstimatePoor);
  }
  estimates.casts_shadow = false;
  list.meshes.push_back(std::move(parts));
  list.meshes.push_back(std::move(estimates));
  list.meshes.push_back(ground(2000.0));
  return list;
}

render::DrawList cloud_draw_list(const std::vector<Eigen::Vector3d>& cloud, const render::Camera& view, double floor_mm, int stride) {
  render::DrawList list;
  list.camera = view;
  render::MeshBatch cubes = render::unit_cube();
  double top = floor_mm + 1.0;
  for (const auto& p : cloud) top = std::max(top, p.z());
  for (std::size_t i = 0; i < cloud.size(); i += std::max(1, stride)) {
    const Eigen::Vector3d& p = cloud[i];
    if (p.z() <= floor_mm) continue;
    Eigen::Matrix4f T = Eigen::Matrix4f::Identity();
    T.diagonal() << 1.2f, 1.2f, 1.2f, 1.0f;
    T.block<3, 1>(0, 3) = p.cast<float>();
    cubes.instance_poses.push_back(T);
    const Eigen::Vector3f c = render::quality_colour(p.z() / top);
    cubes.instance_colours.push_back({c.x(), c.y(), c.z(), 1.0f});
  }
  list.meshes.push_back(std::move(cubes));
  list.meshes.push_back(ground(2000.0));
  return list;
}

void render_png(const render::DrawList& list, int width, int height, const std::string& path) {
  const auto context = render::make_osmesa_context(width, height);
  render::Renderer renderer(*context);
  renderer.draw(list);
  render::write_png(path, renderer.read_pixels());
}

}  // namespace pinch::sensing
