// Rating on estimated poses and its comparison with the true pile's rating.
#include "pinch/sensing/sensed_rating.h"

#include <cmath>
#include <limits>

#include "pinch/collide/scene_collider.h"

namespace pinch::sensing {

double kendall_tau_b(const std::vector<double>& a, const std::vector<double>& b) {
  const std::size_t n = std::min(a.size(), b.size());
  double concordant = 0, discordant = 0, ties_a = 0, ties_b = 0;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      const double da = a[i] - a[j], db = b[i] - b[j];
      if (da == 0 && db == 0) continue;
      if (da == 0) ++ties_a;
      else if (db == 0) ++ties_b;
      else (da * db > 0 ? concordant : discordant) += 1;
    }
  const double denom = std::sqrt((concordant + discordant + ties_a) * (concordant + discordant + ties_b));
  return denom > 0 ? (concordant - discordant) / denom : std::numeric_limits<double>::quiet_NaN();
}

SensedRating rate_sensed(const core::Mesh& part, const SensedPile& sensed, const core::Pile& truth,
                         const core::GripperSpec& gripper, const std::vector<Eigen::Isometry3d>& grasps,
                         const bin_picking::EvaluateOptions& options) {
  SensedRating r;
  collide::SceneCollider seen(part, sensed.estimated.poses, gripper, sensed.estimated.spec.walls);
  seen.set_height_map(collide::HeightMap::of_points(sensed.estimation.unexplained, kHeightMapCell));
  r.sensed = bin_picking::evaluate_pile(seen, sensed.estimated, grasps, options);
  const collide::SceneCollider real(part, truth.poses, gripper, truth.spec.walls);
  bin_picking::EvaluateOptions all = options;
  all.candidates = static_cast<int>(truth.poses.size());
  r.truth = bin_picking::evaluate_pile(real, truth, grasps, all);
  std::vector<double> on_estimate, on_truth;
  for (const auto& c : r.sensed.all)
    if (const int t = sensed.truth_of[c.part]; t >= 0) {
      on_estimate.push_back(static_cast<double>(c.free_grasps.size()));
      on_truth.push_back(static_cast<double>(r.truth.all[t].free_grasps.size()));
    }
  r.compared = static_cast<int>(on_estimate.size());
  r.kendall_tau = kendall_tau_b(on_estimate, on_truth);
  if (!r.sensed.ranked.empty()) {
    const auto& best = r.sensed.ranked.front();
    r.best_estimate = best.part;
    r.best_true_part = sensed.truth_of[best.part];
    r.best_gripper = sensed.estimated.poses[best.part] * grasps[best.best];
    r.best_in_truth = real.blocker(r.best_gripper, r.best_true_part);
  }
  return r;
}

}  // namespace pinch::sensing
