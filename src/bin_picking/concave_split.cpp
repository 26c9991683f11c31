// Convex pieces that bridge a concavity are cut in two until each hull lies close to its own surface samples.
#include "concave_split.h"

#include <LinearMath/btConvexHullComputer.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

namespace pinch::bin_picking {

namespace {

// The cube of side `cell` a point lies in, and that cube packed in one integer (21 bits an axis).
Eigen::Vector3i cell_of(const Eigen::Vector3d& p, double cell) { return (p / cell).array().floor().cast<int>(); }
std::int64_t pack(const Eigen::Vector3i& c) {
  return (static_cast<std::int64_t>(c.x() & 0x1fffff) << 42) | (static_cast<std::int64_t>(c.y() & 0x1fffff) << 21) |
         static_cast<std::int64_t>(c.z() & 0x1fffff);
}

struct Cut {
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  ///< zero: no cut
  double offset = 0.0;
  double gain = 0.0;  ///< mm³ the two halves' hulls hold less than the whole's
  bool below(const Eigen::Vector3d& p) const { return p.dot(normal) < offset; }
};

// The cut of the cloud across one of its two longer principal axes (a cut across the thinnest leaves a face's
// samples as a flat sheet), at one of seven even steps through its extent, whose two hulls hold the least volume
// together, if that is at most kKeptVolume of the whole hull's (a cut that fills in little, a shallow groove along
// the piece, is not worth a piece) and each holds at least kLeastVolume of it.
constexpr double kKeptVolume = 0.85;
constexpr double kLeastVolume = 0.05;
Cut best_cut(const std::vector<Eigen::Vector3d>& cloud, double volume, std::size_t min_points) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : cloud) mean += p / static_cast<double>(cloud.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& p : cloud) cov += (p - mean) * (p - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> pca(cov);
  double best_volume = kKeptVolume * volume;
  Cut best;
  for (int axis = 2; axis >= 1; --axis) {  // Eigen sorts the eigenvalues increasing: 2 is the longest axis
    const Eigen::Vector3d n = pca.eigenvectors().col(axis);
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const auto& p : cloud) lo = std::min(lo, p.dot(n)), hi = std::max(hi, p.dot(n));
    for (int step = 1; step < 8; ++step) {
      const Cut cut{n, lo + step / 8.0 * (hi - lo)};
      std::array<std::vector<Eigen::Vector3d>, 2> halves;
      for (const auto& p : cloud) halves[cut.below(p) ? 0 : 1].push_back(p);
      if (halves[0].size() < min_points || halves[1].size() < min_points) continue;
      const double v0 = hull_of(halves[0]).volume, v1 = hull_of(halves[1]).volume;
      // a half with next to no volume is a sheet of one face's samples, not a limb
      if (std::min(v0, v1) < kLeastVolume * volume) continue;
      if (v0 + v1 < best_volume) best_volume = v0 + v1, best = {n, cut.offset, volume - v0 - v1};
    }
  }
  return best;
}

}  // namespace

PointGrid::PointGrid(const std::vector<Eigen::Vector3d>& cloud, double cell) : cell_(cell) {
  for (const auto& p : cloud) cells_[pack(cell_of(p, cell_))].push_back(p);
}

bool PointGrid::any_within(const Eigen::Vector3d& q, double r) const {
  const Eigen::Vector3i c = cell_of(q, cell_);
  for (int dx = -1; dx <= 1; ++dx)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dz = -1; dz <= 1; ++dz) {
        const auto it = cells_.find(pack(c + Eigen::Vector3i(dx, dy, dz)));
        if (it == cells_.end()) continue;
        for (const auto& p : it->second)
          if ((p - q).squaredNorm() <= r * r) return true;
      }
  return false;
}

bool hull_bridges(const std::vector<Eigen::Vector3d>& points, const std::vector<const PointGrid*>& grids, double gap) {
  btConvexHullComputer hull;
  hull.compute(&points[0].x(), sizeof(Eigen::Vector3d), static_cast<int>(points.size()), 0, 0);
  auto at = [&](int v) { return Eigen::Vector3d(hull.vertices[v].x(), hull.vertices[v].y(), hull.vertices[v].z()); };
  auto near = [&](const Eigen::Vector3d& q) {
    return std::any_of(grids.begin(), grids.end(), [&](const PointGrid* g) { return g->any_within(q, gap); });
  };
  for (int f = 0; f < hull.faces.size(); ++f) {
    const btConvexHullComputer::Edge* first = &hull.edges[hull.faces[f]];
    std::vector<Eigen::Vector3d> corners{at(first->getSourceVertex())};
    for (const auto* e = first->getNextEdgeOfFace(); e != first; e = e->getNextEdgeOfFace()) corners.push_back(at(e->getSourceVertex()));
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (const auto& c : corners) centroid += c / static_cast<double>(corners.size());
    if (!near(centroid)) return true;
    for (const auto& c : corners)
      if (!near(0.5 * (centroid + c))) return true;
  }
  return false;
}

std::vector<Eigen::Vector3d> thinned(const std::vector<Eigen::Vector3d>& cloud, double cell) {
  std::unordered_map<std::int64_t, char> seen;
  std::vector<Eigen::Vector3d> out;
  for (const auto& p : cloud)
    if (seen.emplace(pack(cell_of(p, cell)), 1).second) out.push_back(p);
  return out;
}

void split_concave_pieces(std::vector<std::vector<Eigen::Vector3d>>& clouds, std::vector<std::array<Eigen::Vector3d, 2>>& ends,
                          double gap, double overlap, std::size_t max_pieces) {
  constexpr std::size_t kMinPoints = 20;  // a cut leaves at least this many thinned points on each side
  const double cell = 0.75 * gap;         // the cuts are priced on one sample per cube of this size
  struct Piece {
    std::vector<Eigen::Vector3d> cloud, sparse;  // the piece's samples, and them thinned for pricing cuts
    Cut cut;                                     // its best cut, if its hull bridges
    std::array<Eigen::Vector3d, 2> ends;
  };
  auto plan = [&](Piece& p) {
    bool bridges = false;
    if (p.sparse.size() >= 2 * kMinPoints) {
      const PointGrid grid(p.cloud, gap);
      bridges = hull_bridges(p.cloud, {&grid}, gap);
    }
    p.cut = bridges ? best_cut(p.sparse, hull_of(p.sparse).volume, kMinPoints) : Cut{};
  };
  std::vector<Piece> pieces;
  for (std::size_t i = 0; i < clouds.size(); ++i) {
    pieces.push_back({std::move(clouds[i]), {}, {}, ends[i]});
    pieces.back().sparse = thinned(pieces.back().cloud, cell);
    plan(pieces.back());
  }
  // worst first: the cut that takes the most phantom volume away, until the budget is spent (ties: the first piece)
  while (pieces.size() < max_pieces) {
    std::size_t worst = pieces.size();
    for (std::size_t i = 0; i < pieces.size(); ++i)
      if (!pieces[i].cut.normal.isZero() && (worst == pieces.size() || pieces[i].cut.gain > pieces[worst].cut.gain)) worst = i;
    if (worst == pieces.size()) break;
    const Cut cut = pieces[worst].cut;
    // each half keeps the samples up to `overlap` past the cut (half the samples' spacing): the solid between the
    // last samples on either side is in one hull or both, not in neither
    std::array<Piece, 2> halves;
    for (const auto& q : pieces[worst].cloud) {
      if (q.dot(cut.normal) < cut.offset + overlap) halves[0].cloud.push_back(q);
      if (q.dot(cut.normal) >= cut.offset - overlap) halves[1].cloud.push_back(q);
    }
    for (const auto& q : pieces[worst].sparse) halves[cut.below(q) ? 0 : 1].sparse.push_back(q);
    for (auto& h : halves) {
      h.ends = pieces[worst].ends;  // the halves of a piece share its ends: they stay each other's neighbours
      plan(h);
    }
    pieces[worst] = std::move(halves[0]);  // the halves take the piece's place in the order
    pieces.insert(pieces.begin() + static_cast<long>(worst) + 1, std::move(halves[1]));
  }
  clouds.clear();
  ends.clear();
  for (auto& p : pieces) clouds.push_back(std::move(p.cloud)), ends.push_back(p.ends);
}

}  // namespace pinch::bin_picking
