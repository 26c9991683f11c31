// What both ε methods share: the wrench scale and the rule that turns a hull distance into a Quality.
#pragma once
#include <algorithm>
#include <vector>

#include "pinch/grasp/quality.h"

namespace pinch::grasp {

/// The largest wrench norm: tolerances are relative to it.
inline double epsilon_scale(const std::vector<Wrench>& w) {
  double s = 0.0;
  for (const auto& x : w) s = std::max(s, x.norm());
  return s;
}

/// The origin on the boundary (to rounding) is not strictly inside: not force closure.
inline Quality classify_epsilon(double q, double scale) {
  return q > kBoundaryTolerance * scale ? Quality{q, QualityReason::kStable} : Quality{0.0, QualityReason::kOriginOutside};
}

}  // namespace pinch::grasp
