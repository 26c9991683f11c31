// Exact CSG with CGAL corefinement: the ideal con-rod from extruded prisms, and a part's crossing shells united.
// One of the few translation units that include CGAL: both uses share corefinement's one instantiation.
#include <algorithm>
#include <numeric>
#include <tuple>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>

#include <cmath>
#include <stdexcept>

#include "pinch/geom/conrod.h"
#include "pinch/geom/shell_union.h"
#include "disjoint_sets.h"
#include "surface_mesh.h"

namespace pinch::geom {

namespace {
using cgal::K;
using cgal::SurfaceMesh;
namespace PMP = CGAL::Polygon_mesh_processing;

// closed prism over a convex, counter-clockwise outline, from z0 to z1
SurfaceMesh prism(const std::vector<Eigen::Vector2d>& outline, double z0, double z1) {
  SurfaceMesh m;
  std::vector<SurfaceMesh::Vertex_index> bottom, top;
  for (const auto& p : outline) {
    bottom.push_back(m.add_vertex(K::Point_3(p.x(), p.y(), z0)));
    top.push_back(m.add_vertex(K::Point_3(p.x(), p.y(), z1)));
  }
  const std::size_t n = outline.size();
  for (std::size_t i = 1; i + 1 < n; ++i) {
    m.add_face(top[0], top[i], top[i + 1]);
    m.add_face(bottom[0], bottom[i + 1], bottom[i]);
  }
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    m.add_face(bottom[i], bottom[j], top[j]);
    m.add_face(bottom[i], top[j], top[i]);
  }
  return m;
}

std::vector<Eigen::Vector2d> circle(double cy, double r, int n) {
  std::vector<Eigen::Vector2d> out;
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * M_PI * (i + 0.5) / n;  // half-step offset: no vertex exactly on the rod axis
    out.emplace_back(r * std::cos(a), cy + r * std::sin(a));
  }
  return out;
}

std::vector<Eigen::Vector2d> trapezoid(double y0, double hw0, double y1, double hw1) {
  return {{-hw0, y0}, {hw0, y0}, {hw1, y1}, {-hw1, y1}};
}

SurfaceMesh boolean(SurfaceMesh a, SurfaceMesh b, bool unite, const char* what) {
  SurfaceMesh out;
  const bool ok = unite ? PMP::corefine_and_compute_union(a, b, out) : PMP::corefine_and_compute_difference(a, b, out);
  if (!ok) throw std::runtime_error(std::string("con-rod CSG failed at ") + what);
  return out;
}

// canonical order: CGAL's boolean operations give the same triangles in an order that varies from run to run
// (it follows memory addresses), and every output must be byte-identical whenever it is rebuilt. Vertices
// sorted by coordinates, each triangle rotated to start at its smallest index (orientation kept), triangles sorted.
core::Mesh canonical(const core::Mesh& mesh) {
  std::vector<int> order(mesh.vertices.size());
  std::iota(order.begin(), order.end(), 0);
  auto less = [&](int a, int b) {
    const auto& p = mesh.vertices[a];
    const auto& q = mesh.vertices[b];
    return std::tie(p.x(), p.y(), p.z()) < std::tie(q.x(), q.y(), q.z());
  };
  std::sort(order.begin(), order.end(), less);
  std::vector<int> rank(order.size());
  core::Mesh out;
  for (std::size_t i = 0; i < order.size(); ++i) {
    rank[order[i]] = static_cast<int>(i);
    out.vertices.push_back(mesh.vertices[order[i]]);
  }
  for (const auto& t : mesh.triangles) {
    Eigen::Vector3i r(rank[t[0]], rank[t[1]], rank[t[2]]);
    while (r[0] > r[1] || r[0] > r[2]) r = Eigen::Vector3i(r[1], r[2], r[0]);
    out.triangles.push_back(r);
  }
  std::sort(out.triangles.begin(), out.triangles.end(), [](const Eigen::Vector3i& a, const Eigen::Vector3i& b) {
    return std::tie(a[0], a[1], a[2]) < std::tie(b[0], b[1], b[2]);
  });
  return out;
}
}  // namespace

core::Mesh make_conrod_mesh(const ConrodSpec& s) {
  const int n_big = 96, n_small = 64;
  auto eye = [](double cy, double outer, double bore, double h, int n) {
    return boolean(prism(circle(cy, outer, n), -h, h), prism(circle(cy, bore, n), -h - 1.0, h + 1.0), false, "eye bore");
  };
  SurfaceMesh rod = eye(0.0, s.big_outer, s.big_bore, s.big_half_thickness, n_big);
  rod = boolean(rod, eye(s.centre_distance, s.small_outer, s.small_bore, s.small_half_thickness, n_small), true, "small eye");

  const double y0 = s.big_outer - 3.0, y1 = s.centre_distance - s.small_outer + 3.0;
  auto half_width = [&](double y) {
    return s.shank_half_width_big + (y - y0) / (y1 - y0) * (s.shank_half_width_small - s.shank_half_width_big);
  };
  SurfaceMesh shank = prism(trapezoid(y0, s.shank_half_width_big, y1, s.shank_half_width_small), -s.flange_half_thickness,
                            s.flange_half_thickness);
  // the I-beam: pockets above and below the web, between the flanges
  const double yr0 = s.big_outer + 2.0, yr1 = s.centre_distance - s.small_outer - 2.0;
  const auto pocket = trapezoid(yr0, half_width(yr0) - s.flange_width, yr1, half_width(yr1) - s.flange_width);
  shank = boolean(shank, prism(pocket, s.web_half_thickness, s.flange_half_thickness + 1.0), false, "upper pocket");
  shank = boolean(shank, prism(pocket, -s.flange_half_thickness - 1.0, -s.web_half_thickness), false, "lower pocket");
  rod = boolean(rod, shank, true, "shank");
  PMP::triangulate_faces(rod);
  return canonical(cgal::to_mesh(rod));
}


namespace {
// a closed shell of the part: its faces in file order, its box and six times its signed volume
struct Shell {
  std::vector<int> faces;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = Eigen::Vector3d::Constant(-1e300);
  double volume6 = 0.0;
};

// `piece` after the vertices and triangles already in `all`
void append(core::Mesh& all, const core::Mesh& piece) {
  const int base = static_cast<int>(all.vertices.size());
  all.vertices.insert(all.vertices.end(), piece.vertices.begin(), piece.vertices.end());
  for (const auto& t : piece.triangles) all.triangles.push_back(t + Eigen::Vector3i::Constant(base));
}

// shells as the faces joined through shared vertices, in the order of their first face
std::vector<Shell> shells_of(const core::Mesh& m) {
  std::vector<int> parent(m.vertices.size());
  std::iota(parent.begin(), parent.end(), 0);
  for (const auto& t : m.triangles)
    for (int k = 1; k < 3; ++k) parent[find_root(parent, t[k])] = find_root(parent, t[0]);
  std::vector<int> shell_of_root(m.vertices.size(), -1);
  std::vector<Shell> shells;
  for (int f = 0; f < static_cast<int>(m.triangles.size()); ++f) {
    const auto& t = m.triangles[f];
    int& s = shell_of_root[find_root(parent, t[0])];
    if (s < 0) { s = static_cast<int>(shells.size()); shells.emplace_back(); }
    Shell& shell = shells[s];
    shell.faces.push_back(f);
    for (int k = 0; k < 3; ++k) {
      shell.lo = shell.lo.cwiseMin(m.vertices[t[k]]);
      shell.hi = shell.hi.cwiseMax(m.vertices[t[k]]);
    }
    shell.volume6 += m.vertices[t[0]].dot(m.vertices[t[1]].cross(m.vertices[t[2]]));
  }
  return shells;
}

// groups of solid shells (positive volume) whose boxes overlap, each of two or more, by a sweep along x
std::vector<std::vector<int>> overlapping_groups(const std::vector<Shell>& shells) {
  std::vector<int> solid;
  for (int i = 0; i < static_cast<int>(shells.size()); ++i)
    if (shells[i].volume6 > 0) solid.push_back(i);
  std::sort(solid.begin(), solid.end(), [&](int a, int b) { return shells[a].lo.x() < shells[b].lo.x() || (shells[a].lo.x() == shells[b].lo.x() && a < b); });
  std::vector<int> parent(shells.size());
  std::iota(parent.begin(), parent.end(), 0);
  for (std::size_t i = 0; i < solid.size(); ++i)
    for (std::size_t j = i + 1; j < solid.size() && shells[solid[j]].lo.x() <= shells[solid[i]].hi.x(); ++j) {
      const Shell &a = shells[solid[i]], &b = shells[solid[j]];
      if ((a.lo.array() <= b.hi.array()).all() && (b.lo.array() <= a.hi.array()).all())
        parent[find_root(parent, solid[i])] = find_root(parent, solid[j]);
    }
  std::vector<std::vector<int>> by_root(shells.size());
  for (int i : solid) by_root[find_root(parent, i)].push_back(i);
  std::vector<std::vector<int>> groups;
  for (auto& g : by_root)
    if (g.size() > 1) { std::sort(g.begin(), g.end()); groups.push_back(std::move(g)); }
  std::sort(groups.begin(), groups.end());
  return groups;
}

// The group united, canonical, and how many of its pieces could not be united (`left`, 0 or at least 2). Shells are
// united in pairs, then the pairs in pairs: a large shell with many small ones crossing it is corefined a few
// times, not once per small shell. A pair whose union would not be a manifold surface (shells that share an edge)
// stays two pieces and meets other partners on the next levels, until two levels unite nothing. Empty when
// corefinement throws (a shell crosses itself: every shell of the group is left) or when nothing changed.
core::Mesh group_union(const core::Mesh& m, const std::vector<Shell>& shells, const std::vector<int>& group, int& left) {
  left = 0;
  std::vector<SurfaceMesh> level;
  std::size_t faces_in = 0;
  for (int s : group) {
    level.push_back(cgal::to_surface_mesh(m, shells[s].faces));
    faces_in += level.back().number_of_faces();
  }
  try {
    // a level that unites nothing is tried once more with every piece's partner shifted by one, then it stops
    for (int idle = 0; idle < 2 && level.size() > 1;) {
      bool united = false;
      std::vector<SurfaceMesh> next;
      for (std::size_t k = 0; k + 1 < level.size(); k += 2) {
        SurfaceMesh out;
        if (PMP::corefine_and_compute_union(level[k], level[k + 1], out, CGAL::parameters::throw_on_self_intersection(true),
                                            CGAL::parameters::throw_on_self_intersection(true))) {
          next.push_back(std::move(out));
          united = true;
        } else {  // both corefined along their crossing, each still its own closed surface
          next.push_back(std::move(level[k]));
          next.push_back(std::move(level[k + 1]));
        }
      }
      if (level.size() % 2) next.push_back(std::move(level.back()));
      level = std::move(next);
      idle = united ? 0 : idle + 1;
      if (!united) std::rotate(level.begin(), level.begin() + 1, level.end());
    }
  } catch (const std::exception&) {  // CGAL's Self_intersection_exception
    left = static_cast<int>(group.size());
    return {};
  }
  if (level.size() > 1) left = static_cast<int>(level.size());
  core::Mesh all;
  std::size_t faces_out = 0;
  for (SurfaceMesh& piece : level) {
    PMP::triangulate_faces(piece);
    faces_out += piece.number_of_faces();
    append(all, cgal::to_mesh(piece));
  }
  if (level.size() == group.size() || faces_out == faces_in) return {};  // nothing united, or solids did not touch
  return canonical(all);
}
}  // namespace

ShellUnion unite_crossing_shells(const core::Mesh& closed) {
  ShellUnion result;
  const std::vector<Shell> shells = shells_of(closed);
  if (shells.size() < 2) return result;
  std::vector<bool> replaced(shells.size(), false);
  std::vector<core::Mesh> unions;
  for (const auto& group : overlapping_groups(shells)) {
    int left = 0;
    core::Mesh u = group_union(closed, shells, group, left);
    result.left_crossing += left;
    if (u.triangles.empty()) continue;
    for (int s : group) replaced[s] = true;
    result.united += static_cast<int>(group.size() - shells_of(u).size());
    unions.push_back(std::move(u));
  }
  if (unions.empty()) return result;
  // the shells left alone in file order, then each union
  std::vector<int> index(closed.vertices.size(), -1);
  for (std::size_t s = 0; s < shells.size(); ++s) {
    if (replaced[s]) continue;
    for (int f : shells[s].faces) {
      Eigen::Vector3i t;
      for (int k = 0; k < 3; ++k) {
        int& i = index[closed.triangles[f][k]];
        if (i < 0) { i = static_cast<int>(result.mesh.vertices.size()); result.mesh.vertices.push_back(closed.vertices[closed.triangles[f][k]]); }
        t[k] = i;
      }
      result.mesh.triangles.push_back(t);
    }
  }
  for (const auto& u : unions) append(result.mesh, u);
  return result;
}

}  // namespace pinch::geom
