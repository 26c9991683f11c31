// Evenly spread unit directions (a Fibonacci sphere): where the convex pieces' hulls are sampled by support points.
#pragma once
#include <Eigen/Core>
#include <cmath>
#include <vector>

namespace pinch::bin_picking {

/// `count` unit vectors, the k-th at height z = 1 - 2 (k + 1/2) / count and turned by k golden angles about z.
/// Deterministic, the same on every machine.
inline std::vector<Eigen::Vector3d> sphere_directions(int count) {
  std::vector<Eigen::Vector3d> dirs;
  dirs.reserve(count);
  for (int k = 0; k < count; ++k) {
    const double z = 1 - 2 * (k + 0.5) / count, r = std::sqrt(1 - z * z), a = k * 2.39996322972865332;
    dirs.emplace_back(std::cos(a) * r, std::sin(a) * r, z);
  }
  return dirs;
}

}  // namespace pinch::bin_picking
