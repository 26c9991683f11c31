// Rating on estimated poses and its comparison with the true pile's rating.
#include "pinch/sensing/sensed_rating.h"

#include <algorithm>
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

bool confident_estimate(const SensedPile& s, int k) {
  const PoseEstimate& e = s.estimation.estimates[s.estimate_of[k]];
  return e.fitness >= kPlanFitness && e.consistency >= kPlanConsistency;
}

std::vector<int> planning_order(const SensedPile& s) {
  std::vector<int> order;
  for (bool confident : {false, true})
    for (int k = 0; k < static_cast<int>(s.estimated.poses.size()); ++k)
      if (confident_estimate(s, k) == confident) order.push_back(k);
  return order;
}

SensedRating rate_sensed(const core::Mesh& part, const SensedPile& sensed, const core::Pile& truth,
                         const core::GripperSpec& gripper, const std::vector<Eigen::Isometry3d>& grasps,
                         const bin_picking::EvaluateOptions& options, double clearance) {
  SensedRating r;
  // the estimates in planning order: those not confident enough to pick first (obstacles only), then the
  // confident ones lowest first, so that the last K are the top K candidates
  const std::vector<int> order = planning_order(sensed);
  const int confident = static_cast<int>(std::count_if(order.begin(), order.end(), [&](int k) { return confident_estimate(sensed, k); }));
  core::Pile plan = sensed.estimated;
  std::vector<int> plan_index(order.size());
  for (std::size_t i = 0; i < order.size(); ++i) plan.poses[i] = sensed.estimated.poses[order[i]], plan_index[order[i]] = static_cast<int>(i);
  collide::SceneCollider seen(part, plan.poses, with_clearance(gripper, clearance), plan.spec.walls);
  // every seen point, owned by the estimated part (plan index) that explains it: a candidate's own columns are
  // ignored when its grasps are checked, everything else the camera saw is solid down to the floor
  std::vector<int> pile_index(sensed.estimation.estimates.size(), -1), owners;
  for (std::size_t k = 0; k < sensed.estimate_of.size(); ++k) pile_index[sensed.estimate_of[k]] = plan_index[k];
  for (int o : sensed.estimation.owner) owners.push_back(o >= 0 ? pile_index[o] : -1);
  collide::HeightMap map = collide::HeightMap::of_points(sensed.estimation.points, owners, kHeightMapCell);
  for (const auto& T : plan.poses) {
    float lowest = 1e30f;
    for (const auto& v : part.vertices) lowest = std::min(lowest, static_cast<float>((T * v).z()));
    map.owner_floor.push_back(std::max(0.0f, lowest));
  }
  seen.set_height_map(std::move(map));
  bin_picking::EvaluateOptions eo = options;
  eo.candidates = std::min(options.candidates, confident);
  r.sensed = bin_picking::evaluate_pile(seen, plan, grasps, eo);
  for (auto* list : {&r.sensed.all, &r.sensed.ranked, &r.sensed.pinned})  // back to SensedPile::estimated's indices
    for (auto& c : *list) {
      c.part = order[c.part];
      for (auto& b : c.blocked_by)
        if (b.kind == collide::Blocker::Kind::kPart) b.part = order[b.part];
    }
  const collide::SceneCollider real(part, truth.poses, gripper, truth.spec.walls);
  bin_picking::EvaluateOptions all = options;
  all.candidates = static_cast<int>(truth.poses.size());
  // each named part in the frame its estimate found: a symmetric part's grasp set is not symmetric, so grasp g on
  // truth · S is another grasp of the same surface than g on truth
  core::Pile as_found = truth;
  for (std::size_t t = 0; t < truth.poses.size(); ++t)
    if (sensed.truth[t].estimate >= 0) as_found.poses[t] = truth.poses[t] * sensed.truth[t].error.symmetry;
  r.truth = bin_picking::evaluate_pile(real, as_found, grasps, all);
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
    r.best_gripper = sensed.estimated.poses[best.part] * best.part_T_gripper(best.best, grasps);
    r.best_in_truth = real.blocker(r.best_gripper, r.best_true_part);
  }
  return r;
}

int true_part_of(const SensedPile& sensed, int estimated_part, const core::Pile& truth, const Eigen::Isometry3d& world_T_gripper) {
  if (const int t = sensed.truth_of[estimated_part]; t >= 0) return t;
  int best = -1;
  for (int p = 0; p < static_cast<int>(truth.poses.size()); ++p)
    if (best < 0 || (truth.poses[p].translation() - world_T_gripper.translation()).norm() <
                        (truth.poses[best].translation() - world_T_gripper.translation()).norm())
      best = p;
  return best;
}

bin_picking::ClearPlanner sensed_planner(Sensor& sensor, const core::GripperSpec& gripper, const std::vector<Eigen::Isometry3d>& grasps,
                                         const bin_picking::EvaluateOptions& options, const SensingOptions& sensing) {
  return [&sensor, &gripper, &grasps, options, sensing](const core::Pile& bin, const std::vector<int>& original,
                                                       const bin_picking::ClearHistory& history) {
    if (bin.poses.empty()) return bin_picking::PlannedPick{};
    const SensedPile s = sensor.sense(bin, sensing);
    // planned on the estimate, executed on the true part nearest it
    const bin_picking::PlacePick place = [&](const bin_picking::CandidateRating& option, int g) {
      const Eigen::Isometry3d at = s.estimated.poses[option.part] * option.part_T_gripper(g, grasps);
      return std::pair<int, Eigen::Isometry3d>{true_part_of(s, option.part, bin, at), at};
    };
    return bin_picking::first_untried(rate_sensed(sensor.part(), s, bin, gripper, grasps, options).sensed, original, history, place);
  };
}

}  // namespace pinch::sensing
