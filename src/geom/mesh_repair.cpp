// Repair on import with CGAL's Polygon Mesh Processing and 3D alpha wrapping (one of the few CGAL translation units).
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Constrained_triangulation_face_base_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/shape_predicates.h>
#include <CGAL/Polygon_mesh_processing/distance.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Polygon_mesh_processing/stitch_borders.h>
#include <CGAL/Polygon_mesh_processing/triangulate_hole.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/alpha_wrap_3.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <queue>
#include <stdexcept>

#include "pinch/geom/mesh_report.h"
#include "pinch/geom/mesh_repair.h"
#include "pinch/geom/shell_union.h"
#include "stray_pieces.h"
#include "t_junctions.h"

namespace pinch::geom {

namespace {
using cgal::K;
using cgal::Point;
using cgal::SurfaceMesh;
using cgal::to_mesh;
using cgal::to_surface_mesh;
using cgal::triangle;
using Polygon = std::vector<std::size_t>;
namespace PMP = CGAL::Polygon_mesh_processing;

// Two faces that meet only at one point where each has a corner cross nothing: CGAL reports them because the
// corners are different vertices (a non-manifold vertex the repair split, or a double-sided export's pinched
// corner), but the surface passes through itself nowhere. Asked of CGAL with the corner made one vertex, by its
// exact predicates alone: a constructed intersection overflows on extreme coordinates.
bool touch_at_a_corner(const K::Triangle_3& a, const K::Triangle_3& b) {
  int shared_a = -1, shared_b = -1, shared = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (a[i] == b[j]) shared_a = i, shared_b = j, ++shared;
  if (shared != 1) return false;  // none: a true crossing; two: an edge the repair did not join
  SurfaceMesh two;
  const auto p = two.add_vertex(a[shared_a]);
  const auto a1 = two.add_vertex(a[(shared_a + 1) % 3]), a2 = two.add_vertex(a[(shared_a + 2) % 3]);
  const auto b1 = two.add_vertex(b[(shared_b + 1) % 3]), b2 = two.add_vertex(b[(shared_b + 2) % 3]);
  if (two.add_face(p, a1, a2) == SurfaceMesh::null_face() || two.add_face(p, b1, b2) == SurfaceMesh::null_face()) return false;
  return !PMP::does_self_intersect(two);
}

int count_self_intersections(const SurfaceMesh& sm) {
  std::vector<std::pair<SurfaceMesh::Face_index, SurfaceMesh::Face_index>> pairs;
  PMP::self_intersections(sm, std::back_inserter(pairs));
  int crossing = 0;
  for (const auto& [a, b] : pairs) crossing += !touch_at_a_corner(triangle(sm, a), triangle(sm, b));
  return crossing;
}


}  // namespace

std::vector<int> self_intersecting_faces(const core::Mesh& mesh) {
  const SurfaceMesh sm = to_surface_mesh(mesh);
  if (sm.number_of_faces() != mesh.triangles.size())
    throw std::invalid_argument("self_intersecting_faces: the mesh is not a manifold surface");
  std::vector<std::pair<SurfaceMesh::Face_index, SurfaceMesh::Face_index>> pairs;
  PMP::self_intersections(sm, std::back_inserter(pairs));
  std::vector<int> faces;
  for (const auto& [a, b] : pairs) faces.insert(faces.end(), {static_cast<int>(a.idx()), static_cast<int>(b.idx())});
  std::sort(faces.begin(), faces.end());
  faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
  return faces;
}

namespace {

// A scan's missing side (the face it lay on), or a nut whose top face was lost: open cycles in one plane, a large
// one around smaller ones, the region between them the missing face. Filled one by one, the smaller ones (a bore's
// rim) would close what must stay open and the large one stays open, wrapped at its own size (a blob over the
// bores); closed together, the region between them is triangulated flat and the bores stay open. A single cycle
// (a dome's or a cup's rim: a sheet) is left to the wrap as before.
constexpr double kCapFlatness = 0.02;  // every cycle vertex within this share of the large cycle's extent of its plane

struct Cycle {
  std::vector<SurfaceMesh::Vertex_index> v;
  SurfaceMesh::Halfedge_index h;  // a border halfedge on it
  double extent = 0;
};

// the boundary cycle through border halfedge h: its corners and its box's diagonal
Cycle cycle_at(const SurfaceMesh& sm, SurfaceMesh::Halfedge_index h) {
  Cycle c{{}, h, 0.0};
  CGAL::Bbox_3 box;
  for (auto e : CGAL::halfedges_around_face(h, sm)) c.v.push_back(sm.source(e)), box += sm.point(sm.source(e)).bbox();
  c.extent = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                       CGAL::square(box.zmax() - box.zmin()));
  return c;
}

// every boundary cycle, in CGAL's order
std::vector<Cycle> boundary_cycles(const SurfaceMesh& sm) {
  std::vector<SurfaceMesh::Halfedge_index> heads;
  PMP::extract_boundary_cycles(sm, std::back_inserter(heads));
  std::vector<Cycle> out;
  for (auto h : heads) out.push_back(cycle_at(sm, h));
  return out;
}

using CapVb = CGAL::Triangulation_vertex_base_with_info_2<SurfaceMesh::Vertex_index, K>;
using CapFb = CGAL::Constrained_triangulation_face_base_2<K, CGAL::Triangulation_face_base_with_info_2<int, K>>;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<K, CGAL::Triangulation_data_structure_2<CapVb, CapFb>,
                                                       CGAL::No_constraint_intersection_tag>;

// nesting level of every face: 0 outside, +1 across each constrained edge (CGAL's polygon-with-holes example)
void mark_levels(Cdt& cdt) {
  for (auto f : cdt.all_face_handles()) f->info() = -1;
  std::queue<std::pair<Cdt::Face_handle, int>> todo;
  todo.emplace(cdt.infinite_face(), 0);
  while (!todo.empty()) {
    auto [f, level] = todo.front();
    todo.pop();
    if (f->info() != -1) continue;
    f->info() = level;
    for (int i = 0; i < 3; ++i) {
      const auto n = f->neighbor(i);
      if (n->info() == -1) todo.emplace(n, cdt.is_constrained({f, i}) ? level + 1 : level);
    }
  }
}

// The faces closing `group` (cycles[0] the large one) flat, oriented to continue the surface; empty when the
// cycles do not make a plain region in their plane (crossing or doubled corners)
std::vector<std::array<SurfaceMesh::Vertex_index, 3>> flat_cap(const SurfaceMesh& sm, const std::vector<const Cycle*>& group,
                                                                const Eigen::Vector3d& centre, const Eigen::Matrix3d& axes) {
  Cdt cdt;
  std::size_t corners = 0;
  try {
    for (const Cycle* c : group) {
      std::vector<Cdt::Vertex_handle> vh;
      for (auto v : c->v) {
        const Point& p = sm.point(v);
        const Eigen::Vector3d q = axes.transpose() * (Eigen::Vector3d(p.x(), p.y(), p.z()) - centre);
        const std::size_t before = cdt.number_of_vertices();
        vh.push_back(cdt.insert(K::Point_2(q.x(), q.y())));
        if (cdt.number_of_vertices() == before) return {};  // two corners on one point of the plane
        vh.back()->info() = v;
        ++corners;
      }
      for (std::size_t k = 0; k < vh.size(); ++k) cdt.insert_constraint(vh[k], vh[(k + 1) % vh.size()]);
    }
  } catch (const std::exception&) {  // constraints that cross
    return {};
  }
  if (cdt.number_of_vertices() != corners) return {};  // a constraint split where it met another
  mark_levels(cdt);
  std::vector<std::array<SurfaceMesh::Vertex_index, 3>> faces;
  for (auto f : cdt.finite_face_handles())
    if (f->info() % 2 == 1) faces.push_back({f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()});
  // the border halfedge source -> target must be one of the new faces' own edges
  const auto s = sm.source(group[0]->h), t = sm.target(group[0]->h);
  bool flip = true;
  for (const auto& f : faces)
    for (int k = 0; k < 3; ++k)
      if (f[k] == s && f[(k + 1) % 3] == t) flip = false;
  if (flip)
    for (auto& f : faces) std::swap(f[1], f[2]);
  return faces;
}

// The group's cycles in `m` with their ears trimmed, the large one first: a ragged rim's face with two edges on
// the rim, whose third edge a flat cap would have to take a second time. Cycles of three are kept whole.
std::vector<Cycle> trimmed_rims(SurfaceMesh& m, const std::vector<const Cycle*>& group) {
  std::vector<Cycle> out;
  for (const Cycle* c : group) {
    SurfaceMesh::Halfedge_index seed = c->h;
    for (bool trimmed = true; trimmed;) {
      trimmed = false;
      std::vector<SurfaceMesh::Halfedge_index> rim;
      for (auto e : CGAL::halfedges_around_face(seed, m)) rim.push_back(e);
      if (rim.size() <= 3) break;
      for (std::size_t k = 0; k < rim.size() && !trimmed; ++k) {
        const auto h = rim[k], n = rim[(k + 1) % rim.size()];
        const auto f = m.face(m.opposite(h));
        if (f == SurfaceMesh::null_face() || f != m.face(m.opposite(n))) continue;
        seed = rim[(k + rim.size() - 1) % rim.size()];
        CGAL::Euler::remove_face(m.opposite(h), m);
        trimmed = true;
      }
    }
    out.push_back(cycle_at(m, seed));
  }
  return out;
}

// each large open cycle with the cycles in its plane and within its bounds, closed flat together (see above)
void cap_flat_openings(SurfaceMesh& sm, const RepairOptions& o, double diagonal, RepairReport& r) {
  std::vector<Cycle> cycles = boundary_cycles(sm);
  std::stable_sort(cycles.begin(), cycles.end(), [](const Cycle& a, const Cycle& b) { return a.extent > b.extent; });
  std::vector<bool> used(cycles.size(), false);
  for (std::size_t i = 0; i < cycles.size(); ++i) {
    const Cycle& big = cycles[i];
    if (used[i] || (static_cast<int>(big.v.size()) <= o.max_hole_edges && big.extent <= o.max_hole_fraction * diagonal)) continue;
    auto position = [&](SurfaceMesh::Vertex_index v) { const Point& p = sm.point(v); return Eigen::Vector3d(p.x(), p.y(), p.z()); };
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (auto v : big.v) centre += position(v);
    centre /= static_cast<double>(big.v.size());
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (auto v : big.v) cov += (position(v) - centre) * (position(v) - centre).transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> pca(cov);
    Eigen::Matrix3d axes;  // the plane's two directions, then its normal
    axes << pca.eigenvectors().col(2), pca.eigenvectors().col(1), pca.eigenvectors().col(0);
    const double tol = kCapFlatness * big.extent;
    auto flat = [&](const Cycle& c) {
      return std::all_of(c.v.begin(), c.v.end(), [&](auto v) { return std::abs((position(v) - centre).dot(axes.col(2))) <= tol; });
    };
    if (!flat(big)) continue;
    std::vector<const Cycle*> group{&big};
    std::vector<std::size_t> members;
    for (std::size_t j = i + 1; j < cycles.size(); ++j)
      if (!used[j] && (position(cycles[j].v[0]) - centre).norm() < big.extent && flat(cycles[j]))
        group.push_back(&cycles[j]), members.push_back(j);
    if (group.size() < 2) continue;
    SurfaceMesh trial = sm;
    const std::vector<Cycle> rims = trimmed_rims(trial, group);
    std::vector<const Cycle*> closing;
    for (const Cycle& c : rims) closing.push_back(&c);
    const auto faces = flat_cap(trial, closing, centre, axes);
    if (faces.empty()) continue;
    bool ok = true;
    for (const auto& f : faces) ok = ok && trial.add_face(f[0], f[1], f[2]) != SurfaceMesh::null_face();
    if (!ok) continue;
    sm = std::move(trial);
    used[i] = true;
    for (std::size_t j : members) used[j] = true;
    ++r.openings_capped;
    r.capped_cycles += static_cast<int>(group.size());
    r.cap_faces += static_cast<int>(faces.size());
  }
}

// true when triangle b lists the same three positions as a, in the same cyclic order
bool same_winding(const std::array<Point, 3>& a, const std::array<Point, 3>& b) {
  for (int k = 0; k < 3; ++k)
    if (a[0] == b[k] && a[1] == b[(k + 1) % 3] && a[2] == b[(k + 2) % 3]) return true;
  return false;
}

std::array<Point, 3> corners(const std::vector<Point>& points, const Polygon& p) {
  return {points[p[0]], points[p[1]], points[p[2]]};
}

// the soup repaired, oriented and made a mesh; stitched and its small holes filled
SurfaceMesh repaired(const core::Mesh& m, const RepairOptions& o, RepairReport& r) {
  std::vector<Point> points;
  for (const auto& v : m.vertices) points.emplace_back(v.x(), v.y(), v.z());
  std::vector<Polygon> polygons;
  for (const auto& t : m.triangles) polygons.push_back({std::size_t(t[0]), std::size_t(t[1]), std::size_t(t[2])});
  r.merged_vertices += static_cast<int>(PMP::merge_duplicate_points_in_polygon_soup(points, polygons));
  const std::size_t before = polygons.size();
  PMP::repair_polygon_soup(points, polygons, CGAL::parameters::erase_all_duplicates(false).require_same_orientation(false));
  r.duplicate_faces += static_cast<int>(before - polygons.size());  // exact duplicates are gone after the weld
  // orientation: count the faces whose winding changed (orient_polygon_soup keeps the polygons' order; the
  // corners it splits at non-manifold vertices are new points at the same positions)
  std::vector<std::array<Point, 3>> windings;
  for (const auto& p : polygons) windings.push_back(corners(points, p));
  const std::size_t points_before = points.size();
  PMP::orient_polygon_soup(points, polygons);
  r.split_vertices += static_cast<int>(points.size() - points_before);
  for (std::size_t i = 0; i < polygons.size() && i < windings.size(); ++i)
    if (!same_winding(windings[i], corners(points, polygons[i]))) ++r.reoriented_faces;
  SurfaceMesh sm;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, sm);
  r.stitched_edges += static_cast<int>(PMP::stitch_borders(sm));
  K::Iso_cuboid_3 all = CGAL::bounding_box(points.begin(), points.end());
  const double diagonal = std::sqrt(CGAL::squared_distance(all.min(), all.max()));
  r.t_junctions += cgal::close_t_junctions(sm, kTJunctionTolerance * diagonal);
  const int crossings_before = CGAL::is_closed(sm) ? 0 : count_self_intersections(sm);
  cap_flat_openings(sm, o, diagonal, r);
  // holes: every boundary cycle, smallest first so the order of filling does not depend on the file's order
  std::vector<Cycle> holes = boundary_cycles(sm);
  std::stable_sort(holes.begin(), holes.end(), [](const Cycle& a, const Cycle& b) { return a.v.size() < b.v.size(); });
  for (const Cycle& h : holes) {
    auto left_open = [&] {
      ++r.holes_left;
      r.largest_hole_left = std::max(r.largest_hole_left, h.extent);
    };
    if (static_cast<int>(h.v.size()) > o.max_hole_edges || h.extent > o.max_hole_fraction * diagonal) { left_open(); continue; }
    std::vector<SurfaceMesh::Face_index> added;
    PMP::triangulate_hole(sm, h.h, std::back_inserter(added));
    if (added.empty()) { left_open(); continue; }
    ++r.holes_filled;
    r.fill_faces += static_cast<int>(added.size());
  }
  // after the fills, which close a stray triangle or patch into a pillow
  const cgal::StrayPieces stray = cgal::stray_pieces(sm, true);
  r.stray_pieces += static_cast<int>(stray.pieces.size());
  r.stray_faces += stray.faces;
  if (r.holes_filled > 0 || r.openings_capped > 0) r.fill_self_intersections = std::max(0, count_self_intersections(sm) - crossings_before);
  return sm;
}

double wrap_distance(const SurfaceMesh& wrap, const SurfaceMesh& surface) {
  std::vector<Point> wrap_points(wrap.points().begin(), wrap.points().end());
  std::vector<Point> surface_points(surface.points().begin(), surface.points().end());
  return std::max(PMP::max_distance_to_triangle_mesh<CGAL::Sequential_tag>(wrap_points, surface),
                  PMP::max_distance_to_triangle_mesh<CGAL::Sequential_tag>(surface_points, wrap));
}
}  // namespace

std::string remeshing_defect(const core::Mesh& mesh, int benign_crossings, int known_crossings) {
  SurfaceMesh sm = to_surface_mesh(mesh);
  if (sm.number_of_faces() != mesh.triangles.size())
    return std::to_string(mesh.triangles.size() - sm.number_of_faces()) + " faces do not fit a manifold surface";
  if (!CGAL::is_closed(sm)) return "the surface is not closed";
  int degenerate = 0;
  for (auto f : sm.faces()) degenerate += PMP::is_degenerate_triangle_face(f, sm);
  if (degenerate) return std::to_string(degenerate) + " faces have zero area";
  if (const cgal::StrayPieces stray = cgal::stray_pieces(sm, false); !stray.pieces.empty())
    return std::to_string(stray.pieces.size()) + " pieces enclose almost no volume";
  if (const int crossing = known_crossings >= 0 ? known_crossings : count_self_intersections(sm); crossing > benign_crossings)
    return std::to_string(crossing) + " pairs of faces cross" +
           (benign_crossings ? " (" + std::to_string(benign_crossings) + " of them where holes were filled)" : "");
  return "";
}

core::Mesh alpha_wrap(const core::Mesh& soup, double alpha, double offset) {
  std::vector<Point> points;
  for (const auto& v : soup.vertices) points.emplace_back(v.x(), v.y(), v.z());
  std::vector<std::array<std::size_t, 3>> faces;
  for (const auto& t : soup.triangles) faces.push_back({std::size_t(t[0]), std::size_t(t[1]), std::size_t(t[2])});
  SurfaceMesh wrap;
  CGAL::alpha_wrap_3(points, faces, alpha, offset, wrap);
  core::Mesh out = to_mesh(wrap);
  // the wrap may come out wound inwards: turn it so its normals point out, as every inside test here expects
  double volume6 = 0;
  for (const auto& t : out.triangles) volume6 += out.vertices[t[0]].dot(out.vertices[t[1]].cross(out.vertices[t[2]]));
  if (volume6 < 0)
    for (auto& t : out.triangles) std::swap(t[1], t[2]);
  return out;
}

RepairResult repair_mesh(const core::Mesh& welded, const RepairOptions& o) {
  RepairResult out;
  RepairReport& r = out.report;
  r.enabled = o.repair;
  const MeshReport topology = analyse_mesh(welded);
  // closed by its edges is not enough: two fans that meet at one vertex (a double-sided export's pinched corner)
  // have every edge on two faces, but CGAL's surfaces refuse such a vertex until the repair splits it
  SurfaceMesh sm;
  if (topology.closed || !o.repair) sm = to_surface_mesh(welded);  // built once: the test below and the kept surface
  const bool sound = topology.closed && sm.number_of_faces() == welded.triangles.size() && cgal::stray_pieces(sm, false).pieces.empty();
  if (sound || !o.repair) {
    // a closed, consistently wound mesh is kept as it is (order included) unless its shells cross; so is any
    // mesh with --no-repair
    out.surface = welded;
  } else {
    sm = repaired(welded, o, r);
    out.surface = to_mesh(sm);
  }
  // a surface kept as it was needs no second analysis
  MeshReport after = sound || !o.repair ? topology : analyse_mesh(out.surface);
  if (o.repair && after.closed && after.shells > 1 && after.volume != 0.0) {
    // the union needs shells wound outwards; a part wound inwards as a whole is turned back afterwards, where
    // loading turns every such part
    auto turn = [](core::Mesh& m) { for (auto& t : m.triangles) std::swap(t[1], t[2]); };
    const bool inwards = after.inside_out;
    if (inwards) turn(out.surface);
    ShellUnion u = unite_crossing_shells(out.surface);
    if (inwards) turn(out.surface);
    r.united_shells = u.united;
    r.crossing_shells_left = u.left_crossing;
    if (!u.mesh.triangles.empty()) {
      if (inwards) turn(u.mesh);
      out.surface = std::move(u.mesh);
      sm = to_surface_mesh(out.surface);
      after = analyse_mesh(out.surface);
    }
  }
  r.self_intersections = o.count_self_intersections ? count_self_intersections(sm) : -1;
  if (!o.repair) return out;
  if (after.closed && after.volume != 0.0) return out;
  // still open or broken: alpha-wrap the surface as it now is
  const double diagonal = core::bounds(out.surface).diagonal();
  r.wrapped = true;
  r.wrap_alpha = o.wrap_alpha > 0 ? o.wrap_alpha
                                   : std::min(diagonal, std::max(diagonal / kWrapAlphaDivisor, kWrapHoleFactor * r.largest_hole_left));
  r.wrap_offset = o.wrap_offset > 0 ? o.wrap_offset : r.wrap_alpha / kWrapOffsetDivisor;
  out.solid = alpha_wrap(out.surface, r.wrap_alpha, r.wrap_offset);
  r.wrap_triangles = static_cast<int>(out.solid.triangles.size());
  if (!out.solid.triangles.empty()) r.wrap_distance = wrap_distance(to_surface_mesh(out.solid), sm);
  return out;
}

}  // namespace pinch::geom
