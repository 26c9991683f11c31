// Tally of collision-free grasps per candidate, elimination and rating.
#include "pinch/bin/evaluate.h"

#include <algorithm>

namespace pinch::bin {

PileRating evaluate_pile(const collide::SceneCollider& scene, const core::Pile& pile,
                         const std::vector<Eigen::Isometry3d>& grasps, const EvaluateOptions& options) {
  PileRating out;
  const int n = static_cast<int>(pile.poses.size());
  for (int part = std::max(0, n - options.candidates); part < n; ++part) {
    CandidateRating c;
    c.part = part;
    c.blocked_by.resize(grasps.size());
    for (std::size_t g = 0; g < grasps.size(); ++g) {
      c.blocked_by[g] = scene.blocker(pile.poses[part] * grasps[g], part);
      if (c.blocked_by[g] == collide::kFree) c.free_grasps.push_back(static_cast<int>(g));
    }
    c.best = c.free_grasps.empty() ? -1 : c.free_grasps.front();
    if (options.lift_check > 0.0) {
      Eigen::Isometry3d lifted = pile.poses[part];
      lifted.translation().z() += options.lift_check;
      c.pinned = scene.part_blocker(part, lifted) != collide::kFree;
    }
    out.all.push_back(c);
  }
  for (const auto& c : out.all)
    if (!c.free_grasps.empty() && !(options.lift_check > 0.0 && c.pinned)) out.ranked.push_back(c);
  std::stable_sort(out.ranked.begin(), out.ranked.end(), [](const CandidateRating& a, const CandidateRating& b) {
    return a.free_grasps.size() != b.free_grasps.size() ? a.free_grasps.size() > b.free_grasps.size() : a.part > b.part;
  });
  return out;
}

}  // namespace pinch::bin
