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
  /// 0: the grasp as generated; k > 0: its image under GraspSelection::symmetries[k - 1], pose = S · generated pose
  int symmetry = 0;
};

struct GraspSelection {
  std::string database, database_sha256, part_file, part_sha256, gripper_json;
  std::string rule;        ///< in words, e.g. "top 10% of 801 robust grasps by Q"
  std::vector<SelectedGrasp> grasps;  ///< best first
  /// the part's symmetries S (part frame, mapping the mesh onto itself) the set was closed under, identity left out
  std::vector<Eigen::Isometry3d> symmetries;
};

/// Each grasp followed by its images S · T_part_gripper under `symmetries` (the identity skipped): the same grasp of
/// the same surface with the part turned by S, so its measures are copied. A symmetric part's generated grasps are
/// not symmetric (the θ grid and r's neighbourhoods are not), and a part lying with its other side up would
/// otherwise have fewer of them. The set's rule says how many turns closed it.
void close_under_symmetries(GraspSelection& set, const std::vector<Eigen::Isometry3d>& symmetries);

}  // namespace pinch::core
