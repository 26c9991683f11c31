// Convex pieces of a part for the physics, from its skeleton: the surface split by nearest segment, merged, cut.
#include "pinch/bin_picking/pile.h"

#include "concave_split.h"

#include <LinearMath/btConvexHullComputer.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <tuple>

namespace pinch::bin_picking {

namespace {
struct Piece { Eigen::Vector3d a, b; };  // a stretch of skeleton, part frame, mm

constexpr double kSampleSpacing = 3.0;  // mm between the surface samples the pieces are made of
// a dense scan gives a few samples per triangle, millions in all, and its pieces' hulls took minutes: past this
// many, one sample per cube of kDenseCell mm stands for the surface (a CAD part or a scan of some 100k triangles
// stays below it, and its pieces are what they were)
constexpr std::size_t kMostSamples = 1'000'000;
constexpr double kDenseCell = 0.5;
// a piece's hull may lie at most this far (mm) from its surface samples before it is cut: where the pads close, the
// physics' part must be the part, not its limbs' hull
constexpr double kBridgeGap = 4.0;
// a merge of two pieces is refused when their joint hull lies farther than this from both pieces' samples (unless
// more than kMostConvexPieces would be left): merged into one hull, a big end's ring and the root of its shank
// close the pads on phantom volume between them, and the part rotates out. Twice the cut's gap, so that a merge
// does not undo a shallow cut, and a shank's shallow recess may still be one hull with it.
constexpr double kMergeGap = 2.0 * kBridgeGap;
// neighbouring pieces whose joint hull adds at most this share of their volumes are one limb, and one hull: a pad
// that straddles the cut between two pieces of a straight shank gets, in Bullet as in MuJoCo, contacts whose
// normal is the cut's face, along the shank, which hold a part the pads' friction would not
constexpr double kFreeMerge = 0.03;

std::vector<std::array<Eigen::Vector3d, 2>> pieces_ends(const std::vector<Piece>& pieces) {
  std::vector<std::array<Eigen::Vector3d, 2>> ends;
  for (const auto& p : pieces) ends.push_back({p.a, p.b});
  return ends;
}

}  // namespace

Hull hull_of(const std::vector<Eigen::Vector3d>& cloud) {
  btConvexHullComputer hull;
  hull.compute(&cloud[0].x(), sizeof(Eigen::Vector3d), static_cast<int>(cloud.size()), 0, 0);
  Hull h;
  for (int f = 0; f < hull.faces.size(); ++f) {
    const btConvexHullComputer::Edge* first = &hull.edges[hull.faces[f]];
    const btVector3 o = hull.vertices[first->getSourceVertex()];
    for (const auto* e = first->getNextEdgeOfFace(); e->getTargetVertex() != first->getSourceVertex();
         e = e->getNextEdgeOfFace()) {
      const btVector3 b = hull.vertices[e->getSourceVertex()], c = hull.vertices[e->getTargetVertex()];
      h.volume += o.dot(b.cross(c)) / 6.0;
    }
  }
  h.volume = std::abs(h.volume);
  for (int k = 0; k < hull.original_vertex_index.size(); ++k) h.vertices.push_back(cloud[hull.original_vertex_index[k]]);
  return h;
}

void merge_adjacent_pieces(std::vector<std::vector<Eigen::Vector3d>>& clouds,
                           const std::vector<std::array<Eigen::Vector3d, 2>>& ends, int max_pieces, double free_share,
                           double bridge_gap, int most_pieces) {
  const int n = static_cast<int>(clouds.size());
  if (n <= max_pieces && free_share <= 0.0) return;
  // two pieces are neighbours when they share an end (a node, or a cut within a segment): only neighbours merge,
  // so a merged hull never bridges a bore or the gap between two limbs
  std::vector<std::vector<char>> touching(n, std::vector<char>(n, 0));
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      for (const auto& p : ends[i])
        for (const auto& q : ends[j]) touching[i][j] = touching[j][i] |= (p - q).norm() < 1e-9;
  // prices are hulls of the pieces' hull vertices, not of their dense clouds: the same hulls, at a fraction of
  // the points (the dense hulls had taken half of a 25-part pile's time)
  std::vector<Hull> hulls(n);
  for (int i = 0; i < n; ++i) hulls[i] = hull_of(clouds[i]);
  std::vector<std::unique_ptr<PointGrid>> grids(n);
  if (bridge_gap > 0.0)
    for (int i = 0; i < n; ++i) grids[i] = std::make_unique<PointGrid>(clouds[i], bridge_gap);
  std::vector<char> alive(n, 1);
  // the price of merging two: the volume their joint hull adds beyond their own (what the merge fills in); and
  // whether that hull bridges (-1: not yet asked)
  std::vector<std::vector<double>> price(n, std::vector<double>(n, 0.0));
  std::vector<std::vector<int>> bridging(n, std::vector<int>(n, -1));
  auto joint = [&](int i, int j) {
    std::vector<Eigen::Vector3d> both = hulls[i].vertices;
    both.insert(both.end(), hulls[j].vertices.begin(), hulls[j].vertices.end());
    return hull_of(both);
  };
  auto reprice = [&](int i, int j) {
    price[i][j] = price[j][i] = joint(i, j).volume - hulls[i].volume - hulls[j].volume;
    bridging[i][j] = bridging[j][i] = -1;
  };
  auto bridges = [&](int i, int j) {
    if (bridging[i][j] < 0) bridging[i][j] = bridging[j][i] = hull_bridges(joint(i, j).vertices, {grids[i].get(), grids[j].get()}, bridge_gap);
    return bridging[i][j] == 1;
  };
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      if (touching[i][j]) reprice(i, j);
  for (int left = n; left > 1; --left) {
    // the cheapest neighbours whose joint hull does not bridge, and only past most_pieces the cheapest of all
    // (ties: the lowest indices)
    std::vector<std::tuple<double, int, int>> candidates;
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j)
        if (alive[i] && alive[j] && touching[i][j]) candidates.emplace_back(price[i][j], i, j);
    if (candidates.empty()) break;  // what is left has no neighbours (a skeleton in several pieces)
    std::sort(candidates.begin(), candidates.end());
    auto pick = bridge_gap > 0.0 ? std::find_if(candidates.begin(), candidates.end(),
                                                [&](const auto& c) { return !bridges(std::get<1>(c), std::get<2>(c)); })
                                 : candidates.begin();
    if (pick == candidates.end() && left > most_pieces) pick = candidates.begin();
    if (pick == candidates.end()) break;  // every merge would bridge, and the pieces are few enough
    const auto [cost, bi, bj] = *pick;
    if (left <= max_pieces && cost > free_share * (hulls[bi].volume + hulls[bj].volume)) break;
    hulls[bi] = joint(bi, bj);
    clouds[bi].insert(clouds[bi].end(), clouds[bj].begin(), clouds[bj].end());
    clouds[bj].clear();
    alive[bj] = 0;
    if (bridge_gap > 0.0) grids[bi] = std::make_unique<PointGrid>(clouds[bi], bridge_gap), grids[bj].reset();
    for (int k = 0; k < n; ++k) {
      touching[bi][k] = touching[k][bi] |= touching[bj][k];
      touching[bj][k] = touching[k][bj] = 0;
    }
    touching[bi][bi] = 0;
    for (int k = 0; k < n; ++k)
      if (alive[k] && touching[bi][k]) reprice(bi, k);
  }
  clouds.erase(std::remove_if(clouds.begin(), clouds.end(), [](const auto& c) { return c.empty(); }), clouds.end());
}

std::vector<std::vector<Eigen::Vector3d>> skeleton_convex_pieces(const core::Mesh& mesh, const core::Skeleton& skel,
                                                                 double max_piece_length, int max_pieces) {
  std::vector<Piece> pieces;
  for (int i = 0; i < static_cast<int>(skel.segments.size()); ++i) {
    const Eigen::Vector3d a = skel.nodes[skel.segments[i][0]], b = skel.nodes[skel.segments[i][1]];
    const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / max_piece_length)));
    for (int k = 0; k < n; ++k) pieces.push_back({a + (b - a) * (double(k) / n), a + (b - a) * (double(k + 1) / n)});
  }
  // the surface sampled every 3 mm or closer, not only its vertices: a CAD mesh has none along a flat shank
  std::vector<Eigen::Vector3d> samples = mesh.vertices;
  for (const auto& f : mesh.triangles) {
    const Eigen::Vector3d a = mesh.vertices[f[0]], b = mesh.vertices[f[1]], c = mesh.vertices[f[2]];
    const int n = static_cast<int>(std::ceil(std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()}) / kSampleSpacing));
    for (int i = 0; i <= n; ++i)
      for (int j = 0; i + j <= n; ++j) samples.push_back(a + (b - a) * (double(i) / n) + (c - a) * (double(j) / n));
  }
  if (samples.size() > kMostSamples) samples = thinned(samples, kDenseCell);
  // each piece's cloud holds its own stretch of skeleton too: the surface samples nearest to a piece may be two
  // separate sheets (the outside of the big end and its bore), and the hull of those alone leaves the wall between
  // them uncovered; with the skeleton inside, the hull reaches from the surface in to the skeleton
  std::vector<std::vector<Eigen::Vector3d>> out(pieces.size());
  for (std::size_t p = 0; p < pieces.size(); ++p)
    for (int k = 0; k <= 4; ++k) out[p].push_back(pieces[p].a + (pieces[p].b - pieces[p].a) * (k / 4.0));
  // a sample joins its nearest piece and every piece within 3 mm (the sample spacing) of that distance: the
  // pieces overlap a little, so no sliver between two pieces' samples is left out of both hulls
  std::vector<double> dist(pieces.size());
  for (const auto& v : samples) {
    double nearest = 1e300;
    for (std::size_t p = 0; p < pieces.size(); ++p) {
      const Eigen::Vector3d ab = pieces[p].b - pieces[p].a;
      const double t = std::clamp((v - pieces[p].a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
      dist[p] = (pieces[p].a + t * ab - v).norm();
      nearest = std::min(nearest, dist[p]);
    }
    for (std::size_t p = 0; p < pieces.size(); ++p)
      if (dist[p] <= nearest + kSampleSpacing) out[p].push_back(v);
  }
  std::vector<std::array<Eigen::Vector3d, 2>> ends = pieces_ends(pieces);
  split_concave_pieces(out, ends, kBridgeGap, 0.5 * kSampleSpacing, out.size() + kMaxConcaveCuts);
  merge_adjacent_pieces(out, ends, max_pieces, kFreeMerge, kMergeGap, std::max(max_pieces, kMostConvexPieces));
  out.erase(std::remove_if(out.begin(), out.end(), [](const auto& c) { return c.size() < 9; }), out.end());
  return out;
}

}  // namespace pinch::bin_picking
