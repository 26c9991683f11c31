// The top grasp set used online, as data: what `pinch select` writes (io/grasp_selection_file.h reads and writes it)
// and what `pinch evaluate`, the renderer and the studio take.
#pragma once
#include <Eigen/Geometry>
#include <string>
#include <utility>
#include <vector>

#include "pinch/core/grasp.h"

namespace pinch::core {

struct SelectedGrasp {
  core::GridIndex index;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< T_part_gripper, mm
  double q = 0.0, r = 0.0, Q = 0.0;
  double lambda = -1.0;  ///< load resistance for a straight-down pick; -1: not in the file (an older Pinch's)
  /// the database's further measures (p_hold, registered ones), by name, as `select` found them
  std::vector<std::pair<std::string, double>> measures;
};

struct GraspSelection {
  std::string database, database_sha256, part_file, part_sha256, gripper_json;
  std::string rule;        ///< in words, e.g. "top 10% of 801 robust grasps by Q"
  std::vector<SelectedGrasp> grasps;  ///< best first
};

}  // namespace pinch::core
