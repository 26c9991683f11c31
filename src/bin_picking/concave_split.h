// Cutting convex pieces that bridge a concavity (convex_pieces.cpp's refinement of the skeleton's pieces).
#pragma once
#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace pinch::bin_picking {

/// The convex hull of a cloud (mm): its volume, mm³ (0 for a flat or tiny cloud), and the cloud's points that are
/// its vertices, which stand for the cloud in every later hull (the hull of a union is the hull of its parts'
/// vertices). Defined in convex_pieces.cpp, which merges pieces by it.
struct Hull {
  double volume = 0.0;
  std::vector<Eigen::Vector3d> vertices;
};
Hull hull_of(const std::vector<Eigen::Vector3d>& cloud);

/// A cloud's points bucketed in cubes of `cell` mm: whether any lies within `r` ≤ `cell` of a query costs the 27
/// cubes around it, not the whole cloud. Holds its own copy of the points.
class PointGrid {
 public:
  PointGrid(const std::vector<Eigen::Vector3d>& cloud, double cell);
  bool any_within(const Eigen::Vector3d& q, double r) const;

 private:
  double cell_;
  std::unordered_map<std::int64_t, std::vector<Eigen::Vector3d>> cells_;
};

/// Whether a face of the convex hull of `points` lies farther than `gap` mm from every point the grids hold (tried
/// at each face's centroid and half way from it to each corner): the hull spans a bore, a notch or a bend.
bool hull_bridges(const std::vector<Eigen::Vector3d>& points, const std::vector<const PointGrid*>& grids, double gap);

/// One point of the cloud per cube of `cell` mm (the first in the cloud's order): enough to price cuts by, at a
/// fraction of a dense cloud's points.
std::vector<Eigen::Vector3d> thinned(const std::vector<Eigen::Vector3d>& cloud, double cell);

/// Clouds (pieces' surface samples, mm) whose convex hull has a face farther than `gap` mm from every sample (it
/// spans a bore, a notch, or the bend where two limbs meet) are cut in two across one of their principal axes, where
/// the two hulls hold the least volume, worst first (the cut that fills in the most volume), the halves again, until
/// there are `max_pieces` clouds or no hull bridges. A piece's halves take its place in the order and its `ends`
/// (so that merge_adjacent_pieces sees them as neighbours), and keep the samples up to `overlap` mm past the cut.
void split_concave_pieces(std::vector<std::vector<Eigen::Vector3d>>& clouds, std::vector<std::array<Eigen::Vector3d, 2>>& ends,
                          double gap, double overlap, std::size_t max_pieces);

}  // namespace pinch::bin_picking
