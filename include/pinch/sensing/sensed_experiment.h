// The sensed-pile experiment: over many piles, what pose estimation from a depth camera costs the online stage,
// for each noise model: pose errors, recall, rank agreement with the true poses' rating, and best-option picks.
#pragma once
#include <functional>
#include <vector>

#include "pinch/bin_picking/evaluate.h"
#include "pinch/bin_picking/pick.h"
#include "pinch/bin_picking/pile.h"
#include "pinch/sensing/sensed_pile.h"

namespace pinch::sensing {

struct SensedExperimentSpec {
  int piles = 100;
  core::PileSpec pile;  ///< pile i uses seed pile.seed + i
  std::vector<NoiseModel> noises{NoiseModel::kNone, NoiseModel::kDexNet, NoiseModel::kNguyen, NoiseModel::kDropout};
  bin_picking::EvaluateOptions evaluate;  ///< candidates: the last K added (true poses) or the top K estimates
  bool picks = true;                      ///< the best option picked in Bullet, planned on true and on sensed poses
  bin_picking::PickSpec pick;
};

struct SensedNoiseResult {
  NoiseModel noise = NoiseModel::kNone;
  std::vector<double> translation_mm, rotation_deg;  ///< every visible part's estimate, pooled over the piles
  int visible = 0, found = 0, false_estimates = 0;
  std::vector<double> kendall_tau;  ///< per pile with two or more compared candidates
  int true_held = 0, sensed_held = 0, true_only = 0, sensed_only = 0;  ///< best-option picks
  double mcnemar_p = 1.0;
  double recall() const { return visible ? double(found) / visible : 0.0; }
};

struct SensedExperimentResult {
  int piles = 0;
  std::vector<SensedNoiseResult> rows;  ///< in SensedExperimentSpec::noises' order
};

/// Quantile q of `values` (linear between order statistics); NaN when empty.
double quantile(std::vector<double> values, double q);

/// Runs the experiment: each pile simulated once, rated and picked on its true poses, then for each noise model
/// sensed, rated on the estimates and picked in the true pile. `progress(done, total)` after each pile.
SensedExperimentResult run_sensed_experiment(const bin_picking::PartPileModels& models, Sensor& sensor,
                                             const std::vector<Eigen::Isometry3d>& grasps, const core::GripperSpec& gripper,
                                             const SensedExperimentSpec& spec,
                                             const std::function<void(int, int)>& progress = {});

}  // namespace pinch::sensing
