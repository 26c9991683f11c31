// The entry points of libpinch_open3d.so, the plugin that holds every use of Open3D, and the host's calls into it.
#pragma once
#include "pinch/sensing/pose_estimation.h"

namespace pinch::sensing {

/// estimate_poses and part_symmetries as the plugin computes them; the host reaches them through
/// pinch_plugin_estimate_poses() and pinch_plugin_part_symmetries(), which return their addresses.
Estimation estimate_poses_open3d(const core::Mesh& part, const DepthFrame& frame, const DepthCamera& camera,
                                 const core::BinWalls& walls, const EstimationParams& params);
std::vector<Eigen::Isometry3d> part_symmetries_open3d(const core::Mesh& part, double tolerance_mm);

}  // namespace pinch::sensing
