// The ray-triangle intersection that every ray query of the project uses (Möller-Trumbore).
#pragma once
#include <Eigen/Geometry>
#include <cmath>
#include <optional>

namespace pinch::geom {

/// The parameter t at which origin + t dir meets triangle (a, b, c), edges and corners included; nothing when the
/// ray misses it or runs parallel to its plane (|det| < 1e-14). t may be zero or negative: callers keep the side
/// they need.
inline std::optional<double> ray_triangle(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir, const Eigen::Vector3d& a,
                                          const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d e1 = b - a, e2 = c - a;
  const Eigen::Vector3d h = dir.cross(e2);
  const double det = e1.dot(h);
  if (std::abs(det) < 1e-14) return std::nullopt;
  const Eigen::Vector3d s = origin - a;
  const double u = s.dot(h) / det;
  if (u < 0.0 || u > 1.0) return std::nullopt;
  const Eigen::Vector3d q = s.cross(e1);
  const double v = dir.dot(q) / det;
  if (v < 0.0 || u + v > 1.0) return std::nullopt;
  return e2.dot(q) / det;
}

}  // namespace pinch::geom
