// The bin-clearing loop (clear.h): rate, pick, settle, until empty or stuck.
#include "pinch/bin_picking/clear.h"


namespace pinch::bin_picking {

ClearResult clear_bin(const PileModel& model, const collide::PartModel& surface, const core::Pile& pile,
                      const std::vector<Eigen::Isometry3d>& grasps, const core::GripperSpec& gripper, const ClearSpec& spec,
                      const ClearPlanner& planner) {
  // the true poses' plan: the first valid option's first free grasp that has not failed on that part; a part that
  // failed since the last part came out only when no other part has such a grasp (tried again at once, in much the
  // same pose, it mostly fails again and ends the clearing). With no option left that passes the lift check, the
  // pinned candidates are rated as if none were: a cell that stops picks nothing, and a pinned part picked often
  // comes out from under a light neighbour or shifts the pile so that the next rating finds an option.
  std::set<int> failed_parts;  // pile indices of the parts that failed since the last success
  const ClearPlanner on_true_poses = [&](const core::Pile& bin, const std::vector<int>& original,
                                         const std::set<std::pair<int, int>>& failed) {
    const collide::SceneCollider scene(surface, bin.poses, gripper, bin.spec.walls);
    const auto first_untried = [&](const PileRating& rating) {
      PlannedPick p;
      for (const bool retry : {false, true})
        for (const CandidateRating& option : rating.ranked) {
          if (failed_parts.count(original[option.part]) != static_cast<std::size_t>(retry)) continue;
          for (int g : option.best_first())
            if (!failed.count({original[option.part], g})) {
              p.part = option.part, p.grasp = g, p.world_T_gripper = bin.poses[option.part] * grasps[g];
              return p;
            }
        }
      return p;
    };
    PlannedPick p = first_untried(evaluate_pile(scene, bin, grasps, spec.evaluate));
    if (p.part < 0 && spec.evaluate.lift_check > 0.0) {
      EvaluateOptions pinned_too = spec.evaluate;
      pinned_too.lift_check = 0.0;
      p = first_untried(evaluate_pile(scene, bin, grasps, pinned_too));
      p.pinned = p.part >= 0;
    }
    return p;
  };
  const ClearPlanner& plan = planner ? planner : on_true_poses;
  ClearResult out;
  out.parts = static_cast<int>(pile.poses.size());
  const int max_attempts = spec.max_attempts > 0 ? spec.max_attempts : 2 * out.parts;
  core::Pile bin = pile;
  std::vector<int> original(pile.poses.size());  // bin index -> pile index
  for (std::size_t i = 0; i < original.size(); ++i) original[i] = static_cast<int>(i);
  std::set<std::pair<int, int>> failed;  // (pile index, grasp) picks that failed: not tried again
  int in_a_row = 0;
  while (true) {
    if (bin.poses.empty()) { out.stop = ClearStop::kEmpty; break; }
    if (static_cast<int>(out.attempts.size()) >= max_attempts) { out.stop = ClearStop::kAttemptLimit; break; }
    if (in_a_row >= spec.max_failures_in_a_row) { out.stop = ClearStop::kFailuresInARow; break; }
    const PlannedPick next = plan(bin, original, failed);
    const int part = next.part, grasp = next.grasp;
    if (part < 0) { out.stop = ClearStop::kNoOption; break; }
    const PickResult r = simulate_pick(model, bin, part, next.world_T_gripper, gripper, spec.pick, 0, true);
    out.attempts.push_back({original[part], grasp, static_cast<int>(bin.poses.size()), r.outcome, next.pinned});
    ++out.outcomes[static_cast<int>(r.outcome)];
    bin.poses = r.after;
    if (r.outcome == PickOutcome::kSuccess) {
      ++out.cleared;
      in_a_row = 0;
      failed_parts.clear();
      bin.poses.erase(bin.poses.begin() + part);
      original.erase(original.begin() + part);
    } else {
      ++in_a_row;
      failed.insert({original[part], grasp});
      failed_parts.insert(original[part]);
    }
  }
  out.left = bin.poses;
  out.left_index = original;
  return out;
}

}  // namespace pinch::bin_picking
