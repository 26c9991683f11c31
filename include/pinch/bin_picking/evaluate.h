// Online candidate evaluation (paper §III): every grasp of a set placed on each candidate, checked against the pile.
#pragma once
#include <Eigen/Geometry>
#include <utility>
#include <vector>

#include "pinch/collide/scene_collider.h"
#include "pinch/core/pile.h"

namespace pinch::bin_picking {

struct CandidateRating {
  int part = 0;                    ///< index in the pile's order of addition
  std::vector<int> free_grasps;    ///< indices into the grasp set, in set order (best first for {G})
  std::vector<collide::Blocker> blocked_by;  ///< per grasp: what blocks it (free, the ground, a wall, out of reach, a part)
  int best = -1;                   ///< the first free grasp (the set is ordered best first), -1 if none
  bool pinned = false;             ///< extra: lifted by lift_check mm it hits another part (buried under neighbours)
  double lambda = -1.0;            ///< with EvaluateOptions::loads: λ of `best` in the pile (-1: not computed)
  std::vector<double> free_lambda; ///< with loads: λ of each free grasp in the pile, as free_grasps (else empty)
  /// with EvaluateOptions::raise_off_ground or turn_to_down: the free grasps that are free only moved from their
  /// sampled pose (raised off the ground, or turned toward straight down), each with the T_part_gripper it is picked
  /// with, ascending by grasp
  std::vector<std::pair<int, Eigen::Isometry3d>> turned;
  std::vector<int> raised;  ///< those of `turned` that are raised along -a, not turned, ascending
  /// The pose free grasp g of `grasps` is picked with on this part: moved, or as in the set.
  Eigen::Isometry3d part_T_gripper(int g, const std::vector<Eigen::Isometry3d>& grasps) const;
  bool is_turned(int g) const;  ///< free grasp g is picked moved from its sampled pose (turned or raised)
  bool is_raised(int g) const;  ///< free grasp g is picked raised off the ground
  /// λ of free grasp g in the pile, -1 when not computed or g is not free
  double lambda_of(int g) const;
  /// free_grasps with `best` first (the set's first free one, or with loads the one of largest λ), the rest in set order
  std::vector<int> best_first() const;
};

/// How the valid options are ranked: the paper's count of free grasps, or (beyond the paper, with loads) the load
/// resistance λ of each option's best free grasp for the part as it lies.
enum class OptionOrder { kMostFreeGrasps, kLoadResistance };

/// The paper's evaluation with everything below off; each extra is the paper's own future work.
struct EvaluateOptions {
  int candidates = 15;          ///< the last K parts added
  double lift_check = 0.0;      ///< mm; > 0: a candidate that, lifted this far along world +z, hits a neighbour is pinned
  double approach_path = 0.0;   ///< mm; > 0: the open gripper is also checked every 5 mm back along -a to this distance
  double reach_cone_deg = 0.0;  ///< deg; > 0: approach directions further than this from straight down are unreachable
  bool closing_check = false;   ///< also eliminates a grasp with another part between the open fingers (closing_blocker)
  /// rad; > 0 (needs loads): on a candidate none of whose grasps is free as sampled, each is checked again turned
  /// toward a straight-down pick by at most this (turn_to_down.h), its contacts and λ found again from the mesh; such
  /// an option ranks after every option of grasps as sampled
  double turn_to_down = 0.0;
  /// (needs loads) on a candidate none of whose grasps is free as sampled, each grasp the ground blocks is checked
  /// again moved back along its approach until its lowest point is kRaiseClearance above the ground, at most as far
  /// as its pads are long, its contacts and λ found again from the mesh; tried before turning, ranked as turned
  bool raise_off_ground = false;
  /// Beyond the paper: the set's contact patches (grasp_loads.h). Given, each candidate's best grasp is its free
  /// grasp with the largest λ for the part as it lies (ties: set order), and CandidateRating::lambda is that λ.
  const struct GraspLoads* loads = nullptr;
  /// kLoadResistance (needs loads): largest λ first up to kLambdaEnough, ties by the count of free grasps, then
  /// later part first
  OptionOrder order = OptionOrder::kMostFreeGrasps;
};

struct PileRating {
  std::vector<CandidateRating> ranked;  ///< valid picking options only, in EvaluateOptions::order (ties: later part first)
  std::vector<CandidateRating> pinned;  ///< with a lift check: the candidates with free grasps it pins, in the same order
  std::vector<CandidateRating> all;     ///< every candidate, in pile order
  int valid_options() const { return static_cast<int>(ranked.size()); }
};

/// Rates the candidates of `pile` for the grasp set (T_part_gripper poses, best first).
PileRating evaluate_pile(const collide::SceneCollider& scene, const core::Pile& pile,
                         const std::vector<Eigen::Isometry3d>& grasps, const EvaluateOptions& options = {});

/// λ that is enough: above it the planner for hold ranks options as equals, by the paper's count of free grasps.
/// Above about 3 a larger λ no longer makes a pick hold more often in either engine (the held share by λ in
/// docs/picks.md); what makes such a pick fail is its neighbours, and the count says how clear of them it lies.
inline constexpr double kLambdaEnough = 3.0;
inline constexpr double kPlanLiftCheck = 5.0;   ///< mm: the planner's lift check
inline constexpr double kPlanReachCone = 60.0;  ///< deg: the planner's reach cone
/// mm: the planner's approach path check, as far back as a pick starts (PickSpec::standoff): a grasp free where it
/// closes but reached past a neighbour's overhang ends as collided_on_approach
inline constexpr double kPlanApproachPath = 100.0;
/// mm: how far above the ground a raised grasp's lowest point ends (EvaluateOptions::raise_off_ground): a fingertip
/// that grazes the floor drags on it as it closes. Raises are whole multiples of kRaiseStep, so equal inputs give
/// equal poses.
inline constexpr double kRaiseClearance = 1.0;
inline constexpr double kRaiseStep = 0.5;  ///< mm
/// The planner for picks that hold (beyond the paper): `base` with its options ranked by λ of their best free grasp
/// as the part lies (`loads`: the set's contact patches), and the lift check, the reach cone, the approach path and
/// the closing check applied to them; on a part they leave no grasp, the grasps the ground blocks are tried raised
/// off it, and failing that its grasps are tried turned toward straight down by at most kMostTurnToDown.
EvaluateOptions planned_for_hold(EvaluateOptions base, const struct GraspLoads* loads, double lift_check = kPlanLiftCheck,
                                 double reach_cone_deg = kPlanReachCone, double approach_path = kPlanApproachPath);

/// Sorts valid options in `order` (kLoadResistance reads each option's CandidateRating::lambda, capped at
/// kLambdaEnough), options of turned grasps after the rest.
void rank_options(std::vector<CandidateRating>& options, OptionOrder order);

/// A rating as a scene shows it: options numbered, eliminated candidates marked, the first option's gripper
/// (`grasps` are the rated set's T_part_gripper poses).
core::PileOptions shown_options(const PileRating& rating, const core::Pile& pile, const std::vector<Eigen::Isometry3d>& grasps);

/// The rating of `pile` for `grasps` (T_part_gripper, best first) with the paper's evaluation over the last
/// `candidates` parts, as the scene shows it: `pinch render --pile-grasps`.
core::PileOptions rate_for_display(const core::Mesh& part, const core::Pile& pile, const core::GripperSpec& gripper,
                                   const std::vector<Eigen::Isometry3d>& grasps, int candidates);

}  // namespace pinch::bin_picking
