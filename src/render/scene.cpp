// The draw list a scene's layers (scene_layers.h) build from its loaded data, and the standard views.
#include "pinch/render/scene.h"

#include <algorithm>
#include <cmath>

#include "pinch/render/colour_map.h"
#include "scene_layers.h"

namespace pinch::render {
namespace {

Camera standard_view(ViewDirection view, const Eigen::AlignedBox3d& box, double aspect) {
  Camera cam;
  const Eigen::Vector3d centre = box.center();
  const double radius = std::max(1.0, box.diagonal().norm() / 2);
  Eigen::Vector3d dir;
  if (view == ViewDirection::kTop) dir = Eigen::Vector3d::UnitZ(), cam.up = Eigen::Vector3d::UnitY();
  else if (view == ViewDirection::kFront) dir = -Eigen::Vector3d::UnitY(), cam.up = Eigen::Vector3d::UnitZ();
  else dir = Eigen::Vector3d(1, -1, 0.8).normalized(), cam.up = Eigen::Vector3d::UnitZ();
  const double half = cam.fov_deg * M_PI / 360.0;
  const double fit = radius / std::sin(std::min(half, std::atan(std::tan(half) * aspect)));
  cam.target = centre;
  cam.eye = centre + dir * fit * 0.8;  // the bounding sphere is loose for long parts
  return cam;
}

}  // namespace

DrawList build_draw_list(const Scene& s, const SceneData& d) {
  DrawList list;
  list.background = s.background;
  Eigen::AlignedBox3d box;
  MeshBatch cubes = unit_cube();
  // glyphs, nodes, contacts and the grid are sized for parts of about kDrawnPartDiagonal and shrink with smaller
  // ones, so that a 12 mm nut is not hidden under 12 mm glyphs
  const double k = d.part ? std::min(1.0, d.part->report.bounds.diagonal() / kDrawnPartDiagonal) : 1.0;
  LayerTarget t{list, cubes, box, k, d.gripper ? *d.gripper : core::GripperSpec{}};
  add_part_layer(s, d, t);
  add_skeleton_layer(d, t);
  add_glyph_layer(s, d, t);
  add_pile_layer(s, d, t);
  if (s.grid) add_grid_layer(d, t);
  if (!cubes.instance_poses.empty()) list.meshes.push_back(std::move(cubes));
  if (box.isEmpty()) box.extend(Eigen::Vector3d(-50, -50, -50)), box.extend(Eigen::Vector3d(50, 50, 50));
  list.camera = s.view == ViewDirection::kCamera ? (s.camera ? *s.camera : Camera{}) : standard_view(s.view, box, double(s.width) / s.height);
  return list;
}

}  // namespace pinch::render
