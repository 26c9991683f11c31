// The online stage on a sensed pile: candidates rated on their estimated poses, with collisions against the other
// estimates and a height map of everything the camera saw but the candidate itself; then scored against the truth.
#pragma once
#include <Eigen/Geometry>
#include <vector>

#include "pinch/bin_picking/clear.h"
#include "pinch/bin_picking/evaluate.h"
#include "pinch/core/gripper.h"
#include "pinch/core/mesh.h"
#include "pinch/sensing/sensed_pile.h"

namespace pinch::sensing {

/// mm: the cells of the height map built from the sensed points.
inline constexpr double kHeightMapCell = 2.0;
/// mm the box gripper is grown by on every side for the checks on estimates: a pose estimate is off by a few
/// tenths of a millimetre, and a grasp that only just clears a neighbour on the estimate hits it in the bin.
inline constexpr double kSensedClearance = 1.0;

/// A cell picks only the parts it is sure of: estimates the image sees at least 40 % of (fitness) and sees through
/// at most 2 % of (consistency). The others stay obstacles.
inline constexpr double kPlanFitness = 0.4;
inline constexpr double kPlanConsistency = 0.98;
/// Whether estimated part k (SensedPile::estimated's index) may be picked.
bool confident_estimate(const SensedPile& s, int k);
/// The estimated parts in planning order: the unconfident ones, then the confident ones, each lowest first.
std::vector<int> planning_order(const SensedPile& s);

/// The box gripper grown by `clearance` on every side, its grasp point where it was (a described hand as it is:
/// its meshes are checked as they are).
core::GripperSpec with_clearance(const core::GripperSpec& gripper, double clearance);

struct SensedRating {
  bin_picking::PileRating sensed;  ///< parts are SensedPile::estimated's
  /// the true pile, every part a candidate (for the comparison), each part an estimate names in the symmetric
  /// pose that estimate found
  bin_picking::PileRating truth;
  /// Kendall's τ-b between the free-grasp counts of the sensed candidates named by an estimate and those of the
  /// parts they name; NaN with fewer than two such candidates
  double kendall_tau = 0.0;
  int compared = 0;  ///< candidates in τ
  /// The first sensed option (-1: none) and the true part it names (-1: a false estimate)
  int best_estimate = -1, best_true_part = -1;
  Eigen::Isometry3d best_gripper = Eigen::Isometry3d::Identity();  ///< world frame: the planned grasp of that option
  collide::Blocker best_in_truth;  ///< what the planned gripper hits in the true pile, ignoring the part it names
};

/// Rates `sensed` for the grasp set (T_part_gripper, best first) with `options` (candidates: the top K confident
/// estimates; part indices in the result are SensedPile::estimated's), and scores it against `truth`.
SensedRating rate_sensed(const core::Mesh& part, const SensedPile& sensed, const core::Pile& truth,
                         const core::GripperSpec& gripper, const std::vector<Eigen::Isometry3d>& grasps,
                         const bin_picking::EvaluateOptions& options, double clearance = kSensedClearance);

/// The true part a pick planned at `world_T_gripper` on `sensed` meets: the one its estimate names, or for a false
/// estimate the true part whose origin is nearest the gripper.
int true_part_of(const SensedPile& sensed, int estimated_part, const core::Pile& truth, const Eigen::Isometry3d& world_T_gripper);

/// `pinch clear --sensed`: each pick planned on what `sensor` sees of the bin as it is (the sensed rating's options,
/// each's free grasps best first, skipping those that failed on the part they meet). Keeps references to its
/// arguments.
bin_picking::ClearPlanner sensed_planner(Sensor& sensor, const core::GripperSpec& gripper, const std::vector<Eigen::Isometry3d>& grasps,
                                         const bin_picking::EvaluateOptions& options, const SensingOptions& sensing);

/// Kendall's τ-b of paired values (ties in either list handled); NaN with fewer than two pairs or no untied pair.
double kendall_tau_b(const std::vector<double>& a, const std::vector<double>& b);

}  // namespace pinch::sensing
