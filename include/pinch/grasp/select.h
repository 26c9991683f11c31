// Selection of the top μ of the robust grasps by Q, the set {G} used online (paper Table III).
#pragma once
#include <vector>

#include "pinch/core/grasp_set.h"

namespace pinch::grasp {

/// Robust samples ranked by Q (best first; ties by grid order), then the first floor(percent/100 · robust) of them
/// (at least one when any is robust). Returns flat sample indices. Needs a scored set.
std::vector<std::size_t> top_by_quality(const core::GraspSet& set, double percent);

/// The same, a fixed count instead of a share.
std::vector<std::size_t> top_count_by_quality(const core::GraspSet& set, std::size_t count);

}  // namespace pinch::grasp
