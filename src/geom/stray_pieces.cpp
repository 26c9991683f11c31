// Finding the stray pieces of a surface (connected components by CGAL), and keeping the small bodies that cross the part.
#include "stray_pieces.h"

#include <CGAL/Polygon_mesh_processing/connected_components.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "pinch/geom/mesh_queries.h"
#include "pinch/geom/mesh_repair.h"

namespace pinch::geom::cgal {

namespace {
namespace PMP = CGAL::Polygon_mesh_processing;
using PieceMap = SurfaceMesh::Property_map<SurfaceMesh::Face_index, std::size_t>;

// A small solid piece that crosses the rest of the part (points of its faces inside it and outside) is no speck: a
// pin through a bore, a rib an assembly's export left as its own body. It stays, for the union of crossing shells.
// Pieces of at most kStraySliverShare of the largest's volume (a pillow's is zero) are dropped as before.
constexpr double kStraySliverShare = 1e-6;
void keep_pieces_crossing_the_body(const SurfaceMesh& sm, PieceMap piece, const std::vector<double>& volume6,
                                   double largest, std::vector<bool>& candidate) {
  const std::size_t n = candidate.size();
  std::vector<bool> solid_candidate(n, false);
  bool any = false;
  for (std::size_t i = 0; i < n; ++i) any |= solid_candidate[i] = candidate[i] && volume6[i] > kStraySliverShare * largest;
  if (!any) return;
  // every piece but the candidates, as the inside test's solid
  const core::Mesh body = to_mesh(sm, [&](SurfaceMesh::Face_index f) { return !candidate[piece[f]]; });
  if (body.triangles.empty()) return;
  const MeshQueries inside(body);
  // each face's corners, edge midpoints and centroid: a pin's corners may all stand outside the plate it crosses
  const double w[7][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {.5, .5, 0}, {0, .5, .5}, {.5, 0, .5}, {1. / 3, 1. / 3, 1. / 3}};
  std::vector<int> in(n, 0), out(n, 0);
  for (auto f : sm.faces()) {
    const std::size_t i = piece[f];
    if (!solid_candidate[i]) continue;
    const K::Triangle_3 t = triangle(sm, f);
    for (const auto& c : w) {
      const Eigen::Vector3d p = c[0] * Eigen::Vector3d(t[0].x(), t[0].y(), t[0].z()) +
                                c[1] * Eigen::Vector3d(t[1].x(), t[1].y(), t[1].z()) +
                                c[2] * Eigen::Vector3d(t[2].x(), t[2].y(), t[2].z());
      ++(inside.inside(p) ? in : out)[i];
    }
  }
  // partly inside: it crosses the body and stays; wholly inside, the union would only absorb it, so it goes
  for (std::size_t i = 0; i < n; ++i)
    if (solid_candidate[i] && in[i] > 0 && out[i] > 0) candidate[i] = false;
}

StrayPieces find_stray_pieces(const SurfaceMesh& sm, PieceMap piece) {
  const std::size_t n = PMP::connected_components(sm, piece);
  if (n < 2) return {};
  std::vector<double> volume6(n, 0.0);
  std::vector<int> faces(n, 0);
  std::vector<bool> closed(n, true);
  const Point origin = sm.point(*sm.vertices().begin());  // near the part: no cancellation far from the file's origin
  for (auto f : sm.faces()) {
    const K::Triangle_3 t = triangle(sm, f);
    const K::Vector_3 a = t[0] - origin, b = t[1] - origin, c = t[2] - origin;
    volume6[piece[f]] += CGAL::scalar_product(a, CGAL::cross_product(b, c));
    ++faces[piece[f]];
  }
  for (auto h : sm.halfedges())
    if (sm.is_border(h)) closed[piece[sm.face(sm.opposite(h))]] = false;
  double largest = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (closed[i]) largest = std::max(largest, std::abs(volume6[i]));
  std::vector<bool> candidate(n, false);
  for (std::size_t i = 0; i < n; ++i) candidate[i] = largest > 0 && closed[i] && std::abs(volume6[i]) <= kStrayVolumeShare * largest;
  auto piece_of = [&](SurfaceMesh::Vertex_index v) {
    for (auto h : CGAL::halfedges_around_target(v, sm))
      if (!sm.is_border(h)) return piece[sm.face(h)];
    return n;
  };
  std::map<Point, std::vector<std::size_t>> corners;  // of the candidates: few, and none on a clean part
  for (auto v : sm.vertices())
    if (!sm.is_isolated(v))
      if (const std::size_t i = piece_of(v); i < n && candidate[i]) corners[sm.point(v)].push_back(i);
  if (!corners.empty())
    for (auto v : sm.vertices()) {
      if (sm.is_isolated(v)) continue;
      const auto it = corners.find(sm.point(v));
      if (it == corners.end()) continue;
      const std::size_t own = piece_of(v);
      for (std::size_t i : it->second)
        if (i != own) candidate[i] = false;
    }
  keep_pieces_crossing_the_body(sm, piece, volume6, largest, candidate);
  StrayPieces out;
  for (std::size_t i = 0; i < n; ++i)
    if (candidate[i]) out.pieces.push_back(i), out.faces += faces[i];
  return out;
}

}  // namespace

StrayPieces stray_pieces(SurfaceMesh& sm, bool drop) {
  auto piece = sm.add_property_map<SurfaceMesh::Face_index, std::size_t>("f:piece", 0).first;
  const StrayPieces stray = find_stray_pieces(sm, piece);
  if (drop && !stray.pieces.empty()) PMP::remove_connected_components(sm, stray.pieces, piece);
  sm.remove_property_map(piece);
  if (drop) sm.collect_garbage();
  return stray;
}

}  // namespace pinch::geom::cgal
