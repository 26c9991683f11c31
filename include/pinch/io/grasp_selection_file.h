// The top-μ grasp set used online: a small JSON file that `pinch evaluate` and the studio read.
#pragma once
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "pinch/core/grasp.h"
#include "pinch/core/grasp_set.h"

namespace pinch::io {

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

/// The samples `chosen` (best first) of a scored set, with q, r, Q, λ and every further measure; `database` (may be
/// empty: a set made in memory) and its SHA-256 say where they came from, `rule` how they were chosen.
GraspSelection make_selection(const core::GraspSet& set, const std::vector<std::size_t>& chosen, const std::string& database,
                              const std::string& rule);

/// {"format":"pinch-grasp-set","version":1,...}; transforms are 16 numbers, row-major T_part_gripper.
void write_grasp_selection(const std::string& path, const GraspSelection& s);
/// Strict reader; throws InputError(path, field, why).
GraspSelection read_grasp_selection(const std::string& path);

}  // namespace pinch::io
