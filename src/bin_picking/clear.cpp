// The bin-clearing loop (clear.h): rate, pick, settle, until empty or stuck.
#include "pinch/bin_picking/clear.h"


namespace pinch::bin_picking {

namespace {
PlannedPick first_untried_of(const std::vector<CandidateRating>& options, const std::vector<int>& original,
                             const ClearHistory& history, const PlacePick& place) {
  for (const bool retry : {false, true})
    for (const CandidateRating& option : options)
      for (int g : option.best_first()) {
        const auto [part, at] = place(option, g);
        if (part < 0 || history.failed_parts.count(original[part]) != static_cast<std::size_t>(retry)) continue;
        if (!history.failed.count({original[part], g})) return {part, g, false, at, option.lambda_of(g), option.is_turned(g), option.is_raised(g)};
      }
  return {};
}
}  // namespace

PlannedPick first_untried(const PileRating& rating, const std::vector<int>& original, const ClearHistory& history,
                          const PlacePick& place) {
  PlannedPick p = first_untried_of(rating.ranked, original, history, place);
  if (p.part >= 0) return p;
  p = first_untried_of(rating.pinned, original, history, place);
  p.pinned = p.part >= 0;
  return p;
}

ClearResult clear_bin(const PileModel& model, const collide::PartModel& surface, const core::Pile& pile,
                      const std::vector<Eigen::Isometry3d>& grasps, const core::GripperSpec& gripper, const ClearSpec& spec,
                      const ClearPlanner& planner) {
  // the true poses' plan
  const ClearPlanner on_true_poses = [&](const core::Pile& bin, const std::vector<int>& original, const ClearHistory& history) {
    const collide::SceneCollider scene(surface, bin.poses, gripper, bin.spec.walls);
    const PlacePick place = [&](const CandidateRating& option, int g) {
      return std::pair<int, Eigen::Isometry3d>{option.part, bin.poses[option.part] * option.part_T_gripper(g, grasps)};
    };
    return first_untried(evaluate_pile(scene, bin, grasps, spec.evaluate), original, history, place);
  };
  const ClearPlanner& plan = planner ? planner : on_true_poses;
  ClearResult out;
  out.parts = static_cast<int>(pile.poses.size());
  const int max_attempts = spec.max_attempts > 0 ? spec.max_attempts : 2 * out.parts;
  core::Pile bin = pile;
  std::vector<int> original(pile.poses.size());  // bin index -> pile index
  for (std::size_t i = 0; i < original.size(); ++i) original[i] = static_cast<int>(i);
  ClearHistory history;
  int in_a_row = 0;
  while (true) {
    if (bin.poses.empty()) { out.stop = ClearStop::kEmpty; break; }
    if (static_cast<int>(out.attempts.size()) >= max_attempts) { out.stop = ClearStop::kAttemptLimit; break; }
    if (in_a_row >= spec.max_failures_in_a_row) { out.stop = ClearStop::kFailuresInARow; break; }
    const PlannedPick next = plan(bin, original, history);
    const int part = next.part, grasp = next.grasp;
    if (part < 0) { out.stop = ClearStop::kNoOption; break; }
    const PickResult r = simulate_pick(model, bin, part, next.world_T_gripper, gripper, spec.pick, 0, true);
    out.attempts.push_back({original[part], grasp, static_cast<int>(bin.poses.size()), r.outcome, next.pinned, next.lambda,
                            next.moved && !next.raised, next.raised});
    ++out.outcomes[static_cast<int>(r.outcome)];
    bin.poses = r.after;
    if (r.outcome == PickOutcome::kSuccess) {
      ++out.cleared;
      in_a_row = 0;
      history.failed_parts.clear();
      bin.poses.erase(bin.poses.begin() + part);
      original.erase(original.begin() + part);
    } else {
      ++in_a_row;
      history.failed.insert({original[part], grasp});
      history.failed_parts.insert(original[part]);
    }
  }
  out.left = bin.poses;
  out.left_index = original;
  return out;
}

}  // namespace pinch::bin_picking
