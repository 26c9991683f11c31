// The convex pieces' fit to the part: their hulls' volume and how far they stand off it where it is not.
#include "pinch/bin_picking/pieces_fit.h"

#include <algorithm>
#include <cmath>

#include "concave_split.h"
#include "sphere_directions.h"
#include "pinch/geom/mesh_queries.h"

namespace pinch::bin_picking {

constexpr int kDirections = 100;  // support directions of each hull whose points are paired

PiecesFit fit_of_pieces(const core::Mesh& solid, const std::vector<std::vector<Eigen::Vector3d>>& pieces) {
  PiecesFit fit;
  fit.pieces = static_cast<int>(pieces.size());
  const geom::MeshQueries queries(solid);
  const std::vector<Eigen::Vector3d> dirs = sphere_directions(kDirections);
  for (const auto& piece : pieces) {
    if (piece.empty()) continue;
    fit.hull_volume += hull_of(piece).volume;
    std::vector<Eigen::Vector3d> corners;
    for (const auto& d : dirs)
      corners.push_back(*std::max_element(piece.begin(), piece.end(), [&](const auto& a, const auto& b) { return d.dot(a) < d.dot(b); }));
    for (std::size_t i = 0; i < corners.size(); ++i)
      for (std::size_t j = i + 1; j < corners.size(); ++j) {
        const Eigen::Vector3d m = 0.5 * (corners[i] + corners[j]);
        if (!queries.inside(m)) fit.deepest_outside = std::max(fit.deepest_outside, queries.distance(m));
      }
  }
  return fit;
}

}  // namespace pinch::bin_picking
