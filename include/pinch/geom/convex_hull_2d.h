// The convex hull of points in a plane.
#pragma once
#include <Eigen/Core>
#include <vector>

namespace pinch::geom {

/// The corners of the points' convex hull, counter-clockwise from the lowest x (then y), by Andrew's monotone
/// chain: repeated points (within 1e-12) and points on an edge (a turn of at most 1e-12) dropped, so that equal
/// inputs give the same corners in the same order. Fewer than three distinct points come back sorted.
std::vector<Eigen::Vector2d> convex_hull_2d(std::vector<Eigen::Vector2d> points);

}  // namespace pinch::geom
