// Ranking of robust grasps by Q.
#include "pinch/grasp/select.h"

#include <algorithm>
#include <cmath>

namespace pinch::grasp {

static std::vector<std::size_t> ranked(const core::GraspSet& set) {
  std::vector<std::size_t> robust;
  for (std::size_t i = 0; i < set.samples.size(); ++i)
    if (set.scores.flags[i] & core::GraspScores::kRobust) robust.push_back(i);
  std::stable_sort(robust.begin(), robust.end(), [&](std::size_t a, std::size_t b) { return set.scores.Q[a] > set.scores.Q[b]; });
  return robust;
}

std::vector<std::size_t> top_count_by_quality(const core::GraspSet& set, std::size_t count) {
  std::vector<std::size_t> r = ranked(set);
  if (r.size() > count) r.resize(count);
  return r;
}

std::vector<std::size_t> top_by_quality(const core::GraspSet& set, double percent) {
  std::vector<std::size_t> r = ranked(set);
  const std::size_t keep = std::max<std::size_t>(r.empty() ? 0 : 1, static_cast<std::size_t>(std::floor(percent / 100.0 * r.size() + 1e-9)));
  if (r.size() > keep) r.resize(keep);
  return r;
}

}  // namespace pinch::grasp
