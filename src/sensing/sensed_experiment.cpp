// The sensed-pile experiment's loop over piles and noise models, and its tallies.
#include "pinch/sensing/sensed_experiment.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "pinch/bin_picking/statistics.h"
#include "pinch/collide/scene_collider.h"
#include "pinch/sensing/sensed_rating.h"

namespace pinch::sensing {

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const double x = q * (v.size() - 1);
  const std::size_t i = static_cast<std::size_t>(std::floor(x));
  return i + 1 < v.size() ? v[i] + (x - i) * (v[i + 1] - v[i]) : v.back();
}

namespace {

bool held(const bin_picking::PileModel& model, const core::Pile& pile, int part, const Eigen::Isometry3d& world_T_gripper,
          const core::GripperSpec& gripper, const bin_picking::PickSpec& spec) {
  return bin_picking::simulate_pick(model, pile, part, world_T_gripper, gripper, spec).outcome == bin_picking::PickOutcome::kSuccess;
}

void tally_pile(const SensedPile& s, const SensedRating& r, SensedNoiseResult& row) {
  row.visible += s.visible();
  row.found += s.found();
  for (const auto& t : s.truth)
    if (t.visible && t.estimate >= 0) row.translation_mm.push_back(t.error.translation_mm), row.rotation_deg.push_back(t.error.rotation_deg);
  row.false_estimates += static_cast<int>(std::count(s.truth_of.begin(), s.truth_of.end(), -1));
  if (r.compared >= 2 && std::isfinite(r.kendall_tau)) row.kendall_tau.push_back(r.kendall_tau);
}

}  // namespace

SensedExperimentResult run_sensed_experiment(const bin_picking::PartPileModels& models, Sensor& sensor,
                                             const std::vector<Eigen::Isometry3d>& grasps, const core::GripperSpec& gripper,
                                             const SensedExperimentSpec& spec, const std::function<void(int, int)>& progress) {
  const bin_picking::PileModel& model = models.model;
  SensedExperimentResult out;
  out.piles = spec.piles;
  for (NoiseModel n : spec.noises) {
    SensedNoiseResult row;
    row.noise = n;
    out.rows.push_back(row);
  }
  for (int i = 0; i < spec.piles; ++i) {
    core::PileSpec ps = spec.pile;
    ps.seed = spec.pile.seed + static_cast<unsigned>(i);
    const core::Pile pile = bin_picking::simulate_pile(model, ps);
    const collide::SceneCollider real(models.surface(), pile.poses, gripper, pile.spec.walls);
    const bin_picking::PileRating truth = bin_picking::evaluate_pile(real, pile, grasps, spec.evaluate);
    bool true_held = false;
    if (spec.picks && !truth.ranked.empty()) {
      const auto& b = truth.ranked.front();
      true_held = held(model, pile, b.part, pile.poses[b.part] * b.part_T_gripper(b.best, grasps), gripper, spec.pick);
    }
    for (SensedNoiseResult& row : out.rows) {
      SensingOptions so;
      so.noise = row.noise;
      so.seed = ps.seed;
      const SensedPile s = sensor.sense(pile, so);
      const SensedRating r = rate_sensed(sensor.part(), s, pile, gripper, grasps, spec.evaluate);
      tally_pile(s, r, row);
      if (!spec.picks) continue;
      bool sensed_held = false;
      if (r.best_estimate >= 0) {
        const int part = true_part_of(s, r.best_estimate, pile, r.best_gripper);
        sensed_held = held(model, pile, part, r.best_gripper, gripper, spec.pick);
      }
      row.true_held += true_held, row.sensed_held += sensed_held;
      row.true_only += true_held && !sensed_held, row.sensed_only += sensed_held && !true_held;
    }
    if (progress) progress(i + 1, spec.piles);
  }
  for (SensedNoiseResult& row : out.rows) row.mcnemar_p = bin_picking::mcnemar_exact_p(row.true_only, row.sensed_only);
  return out;
}

}  // namespace pinch::sensing
