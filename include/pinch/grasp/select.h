// Selection of the top μ of the robust grasps by Q, the set {G} used online (paper Table III); the ranking itself
// is plain data over a scored set and lives in core (the renderer's "top" filter uses it too).
#pragma once
#include "pinch/core/grasp_set.h"

namespace pinch::grasp {

using core::top_by_quality;
using core::top_count_by_quality;

}  // namespace pinch::grasp
