// How closely the physics' convex pieces follow a part: how many, how much they hold, how far they reach outside it.
#pragma once
#include <Eigen/Core>
#include <vector>

#include "pinch/core/mesh.h"

namespace pinch::bin_picking {

struct PiecesFit {
  int pieces = 0;
  double hull_volume = 0.0;      ///< mm³, the pieces' hulls summed (overlaps counted twice)
  double deepest_outside = 0.0;  ///< mm, the farthest point of a hull outside the solid from its surface (estimated)
};

/// The fit of `pieces` (surface samples, part frame, mm: skeleton_convex_pieces) to `solid` (closed). The deepest
/// point is sought among the midpoints of each hull's support points in 100 evenly spread directions, each tested
/// for inside and measured to the surface by CGAL's AABB tree: where the pads would close on air. Deterministic.
PiecesFit fit_of_pieces(const core::Mesh& solid, const std::vector<std::vector<Eigen::Vector3d>>& pieces);

}  // namespace pinch::bin_picking
