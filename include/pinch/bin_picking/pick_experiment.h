// The pick experiment (beyond the paper): over many piles, {G}'s and {N}'s best options picked in Bullet, bins
// cleared, the extra checks' eliminations tested, and how well q, r and Q predict whether a grasp holds.
#pragma once
#include <array>
#include <functional>
#include <string>
#include <utility>
#include <string_view>
#include <vector>

#include "pinch/bin_picking/clear.h"
#include "pinch/bin_picking/experiment.h"
#include "pinch/bin_picking/statistics.h"

namespace pinch::bin_picking {

/// The beyond-the-paper checks that get a column: each is turned on alone over the experiment's evaluation.
/// closing_check: the space the fingers sweep as they close (collide::SceneCollider::closing_blocker); on when its
/// setting is > 0.
inline constexpr std::array<std::string_view, 4> kCheckNames{"lift_check", "approach_path", "reach_cone", "closing_check"};
inline constexpr std::size_t kChecks = kCheckNames.size();

struct PickExperimentSpec {
  ExperimentSpec piles;           ///< piles, their spec, the evaluation the options come from, threads
  PickSpec pick;
  int picks_per_pile = 20;        ///< grasps of the prediction set picked per pile (at least), spread over its order
  int clear_piles = 20;           ///< the first this many piles are also cleared with {G} and with {N}
  int max_failures_in_a_row = 5;  ///< clearing stops after this many failed picks in a row
  std::array<double, kChecks> checks{kPlanLiftCheck, 100.0, kPlanReachCone, 1.0};  ///< the checks' settings, in kCheckNames' order: mm, mm, deg, on
  double epsilon = core::Params{}.epsilon;  ///< mm: the soft-finger tolerance of the contacts λ is computed from
  /// each option's best grasp is the free grasp with the largest λ as the part lies, not the set's first free one
  bool rank_by_load = false;
  /// beyond the paper, a planner for picks that hold: options ranked by λ as the part lies (rank_by_load on), and
  /// the lift check, the reach cone and the closing check applied to the options themselves
  bool plan_for_hold = false;
  /// the prediction set's picks are made in both engines: `pick.engine` gives every outcome, the other engine a
  /// second outcome for each trial (agreement, Cohen's κ, and the measures' AUC on its labels)
  bool both_engines = false;
};

/// A pick of one grasp of the prediction set, from the pile as it lay.
struct GraspTrial {
  int pile = 0, part = 0, grasp = 0;
  PickOutcome outcome = PickOutcome::kSuccess;
  double lambda = 0.0;  ///< λ of the grasp for the part as it lay (grasp_loads.h)
  int other = -1;       ///< with both engines: the other engine's PickOutcome, as an int; -1 none
  bool turned = false;  ///< picked turned toward straight down (EvaluateOptions::turn_to_down), not as in the set
  Eigen::Isometry3d part_T_gripper = Eigen::Isometry3d::Identity();  ///< the pose it was picked with
};

/// One check's effect on {G}'s options in a pile.
struct CheckEffect {
  int removed = 0, removed_succeeded = 0;  ///< options it eliminates, and how many of their picks held
  int kept = 0, kept_succeeded = 0;        ///< options it keeps, likewise
  int best = -1;                           ///< the best option with the check on: -1 none, 0 failed, 1 held
};

struct PilePicks {
  unsigned seed = 0;
  int options_generated = 0, options_nominal = 0;
  int best_generated = -1, best_nominal = -1;  ///< -1: no option; 0: the best option's pick failed; 1: it held
  PickOutcome outcome_generated = PickOutcome::kSuccess, outcome_nominal = PickOutcome::kSuccess;
  int option_picks = 0, option_successes = 0;  ///< every {G} option's best grasp picked
  int picks = 0;                               ///< simulated in this pile, clearing included
  std::array<CheckEffect, kChecks> checks;
  bool cleared = false;                        ///< this pile was also cleared
  ClearResult clear_generated, clear_nominal;
};

struct PickExperimentResult {
  std::vector<PilePicks> piles;
  std::vector<GraspTrial> trials;  ///< in pile order
};

/// Runs it: pile i uses seed + i as run_experiment's piles do. `predict` are the poses of the set whose grasps are
/// picked for the prediction figures (T_part_gripper, in that set's order); empty: {G}, whose picks for the options
/// then count among them. Deterministic, whatever the threads.
PickExperimentResult run_pick_experiment(const geom::Part& part, const core::Skeleton& skeleton, const core::GripperSpec& gripper,
                                         const std::vector<Eigen::Isometry3d>& generated, const std::vector<Eigen::Isometry3d>& nominal,
                                         const std::vector<Eigen::Isometry3d>& predict, const PickExperimentSpec& spec,
                                         const std::function<void(std::size_t, std::size_t)>& progress = {});

/// The figures of the README's table.
struct PickExperimentSummary {
  Estimate success_generated, success_nominal;  ///< share of piles with an option whose best option's pick held
  int generated_only = 0, nominal_only = 0;     ///< piles where only that set's best pick held (both had options)
  double mcnemar_p = 1.0;
  PairedTTest clearance;                        ///< cleared share per cleared pile, {G} against {N}
  struct Predictor {
    std::string name;
    Estimate auc, rho;  ///< of the score against success over the trials
  };
  std::vector<Predictor> predictors;  ///< in the order the scores were given
  std::vector<Predictor> predictors_other;  ///< the same on the other engine's labels, with both engines
  int both_picked = 0, engines_agree = 0;   ///< trials picked in both engines, and those with the same held verdict
  double kappa = 0.0;                       ///< Cohen's κ of the two engines' held verdicts
  Estimate trial_success;
  std::array<int, kPickOutcomeNames.size()> trial_outcomes{};
  struct Check { int removed = 0, removed_succeeded = 0, kept = 0, kept_succeeded = 0; Estimate best; };
  std::array<Check, kChecks> checks;
  Estimate option_success;                      ///< over every {G} option's best-grasp pick
};
/// `scores`: each a name and the prediction set's score by grasp index (higher predicting success).
PickExperimentSummary summarize(const PickExperimentResult& r,
                                const std::vector<std::pair<std::string, std::vector<double>>>& scores);

}  // namespace pinch::bin_picking
