// Lengths and point distances on the skeleton.
#include "pinch/core/skeleton.h"

#include <algorithm>
#include <limits>

namespace pinch::core {

double Skeleton::total_length() const {
  double sum = 0.0;
  for (int i = 0; i < static_cast<int>(segments.size()); ++i) sum += length(i);
  return sum;
}

double distance_to_skeleton(const Skeleton& s, const Eigen::Vector3d& x) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& seg : s.segments) {
    const Eigen::Vector3d a = s.nodes[seg[0]], ab = s.nodes[seg[1]] - a;
    const double l2 = ab.squaredNorm();
    const double t = l2 > 0.0 ? std::clamp((x - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
    best = std::min(best, (a + t * ab - x).norm());
  }
  return best;
}

}  // namespace pinch::core
