// The pose estimation's public functions: Open3D's work is in the plugin libpinch_open3d.so, opened on the first
// estimate; the pose error is plain geometry.
#include "pinch/core/backend.h"
#include "pose_estimation_plugin.h"

namespace pinch::sensing {

Estimation estimate_poses(const core::Mesh& part, const DepthFrame& frame, const DepthCamera& camera,
                          const core::BinWalls& walls, const EstimationParams& params) {
  static const auto f = core::plugin_function<decltype(&estimate_poses_open3d)>("open3d", "pinch_plugin_estimate_poses");
  return f(part, frame, camera, walls, params);
}

std::vector<Eigen::Isometry3d> part_symmetries(const core::Mesh& part, double tolerance_mm) {
  static const auto f = core::plugin_function<decltype(&part_symmetries_open3d)>("open3d", "pinch_plugin_part_symmetries");
  return f(part, tolerance_mm);
}

std::vector<Eigen::Isometry3d> part_symmetries(const core::Mesh& part) {
  return part_symmetries(part, 0.002 * core::bounds(part).diagonal());
}

PoseError pose_error(const Eigen::Isometry3d& estimate, const Eigen::Isometry3d& truth,
                     const std::vector<Eigen::Isometry3d>& symmetries, const Eigen::Vector3d& centroid) {
  PoseError best{1e300, 1e300, Eigen::Isometry3d::Identity()};
  for (const auto& S : symmetries) {
    const Eigen::Isometry3d t = truth * S;
    const double dt = (estimate * centroid - t * centroid).norm();
    const double dr = Eigen::AngleAxisd(t.linear().transpose() * estimate.linear()).angle() * 180.0 / M_PI;
    if (dr + dt < best.rotation_deg + best.translation_mm) best = {dt, dr, S};
  }
  return best;
}

}  // namespace pinch::sensing
