// The bin-clearing loop (clear.h): rate, pick, settle, until empty or stuck.
#include "pinch/bin_picking/clear.h"

#include <set>
#include <utility>

namespace pinch::bin_picking {

ClearResult clear_bin(const PileModel& model, const collide::PartModel& surface, const core::Pile& pile,
                      const std::vector<Eigen::Isometry3d>& grasps, const core::GripperSpec& gripper, const ClearSpec& spec) {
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
    int part = -1, grasp = -1;
    {
      const collide::SceneCollider scene(surface, bin.poses, gripper, bin.spec.walls);
      const PileRating rating = evaluate_pile(scene, bin, grasps, spec.evaluate);
      for (const CandidateRating& option : rating.ranked) {
        for (int g : option.best_first())
          if (!failed.count({original[option.part], g})) { part = option.part, grasp = g; break; }
        if (part >= 0) break;
      }
    }
    if (part < 0) { out.stop = ClearStop::kNoOption; break; }
    const PickResult r = simulate_pick(model, bin, part, bin.poses[part] * grasps[grasp], gripper, spec.pick, 0, true);
    out.attempts.push_back({original[part], grasp, static_cast<int>(bin.poses.size()), r.outcome});
    ++out.outcomes[static_cast<int>(r.outcome)];
    bin.poses = r.after;
    if (r.outcome == PickOutcome::kSuccess) {
      ++out.cleared;
      in_a_row = 0;
      bin.poses.erase(bin.poses.begin() + part);
      original.erase(original.begin() + part);
    } else {
      ++in_a_row;
      failed.insert({original[part], grasp});
    }
  }
  out.left = bin.poses;
  out.left_index = original;
  return out;
}

}  // namespace pinch::bin_picking
