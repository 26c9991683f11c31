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

core::GripperSpec with_clearance(const core::GripperSpec& g, double c) {
  if (g.meshes) return g;
  core::GripperSpec out = g;
  out.max_opening -= 2 * c, out.finger_thickness += 2 * c;  // the fingers' centres stay, each face moves out by c
  out.finger_width += 2 * c, out.finger_length += 2 * c, out.insertion_depth += c;
  out.palm_width += 2 * c, out.palm_depth += 2 * c, out.palm_height += 2 * c;
  return out;
}

SensedRating rate_sensed(const core::Mesh& part, const SensedPile& sensed, const core::Pile& truth,
                         const core::GripperSpec& gripper, const std::vector<Eigen::Isometry3d>& grasps,
                         const bin_picking::EvaluateOptions& options, double clearance) {
  SensedRating r;
  collide::SceneCollider seen(part, sensed.estimated.poses, with_clearance(gripper, clearance), sensed.estimated.spec.walls);
  // every seen point, owned by the estimated part (pile index) that explains it: a candidate's own columns are
  // ignored when its grasps are checked, everything else the camera saw is solid down to the floor
  std::vector<int> pile_index(sensed.estimation.estimates.size(), -1), owners;
  for (std::size_t k = 0; k < sensed.estimate_of.size(); ++k) pile_index[sensed.estimate_of[k]] = static_cast<int>(k);
  for (int o : sensed.estimation.owner) owners.push_back(o >= 0 ? pile_index[o] : -1);
  seen.set_height_map(collide::HeightMap::of_points(sensed.estimation.points, owners, kHeightMapCell));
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
