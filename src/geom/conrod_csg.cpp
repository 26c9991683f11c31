// The ideal con-rod as CAD would model it: exact CSG of extruded prisms with CGAL corefinement (sharp edges, few triangles).
// This is one of the few translation units that include CGAL (each costs ~30 s and ~1 GB to compile).
#include <algorithm>
#include <tuple>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Surface_mesh.h>

#include <cmath>
#include <stdexcept>

#include "pinch/geom/conrod.h"

namespace pinch::geom {

namespace {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using SurfaceMesh = CGAL::Surface_mesh<K::Point_3>;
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

  core::Mesh mesh;
  std::vector<int> index(rod.number_of_vertices() + rod.number_of_removed_vertices(), -1);
  for (auto v : rod.vertices()) {
    const auto& p = rod.point(v);
    index[v.idx()] = static_cast<int>(mesh.vertices.size());
    mesh.vertices.emplace_back(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  }
  for (auto f : rod.faces()) {
    int k = 0;
    Eigen::Vector3i tri;
    for (auto v : CGAL::vertices_around_face(rod.halfedge(f), rod)) tri[k++] = index[v.idx()];
    mesh.triangles.push_back(tri);
  }
  // canonical order: CGAL's boolean operations give the same triangles in an order that varies from run to run
  // (it follows memory addresses), and the bundled file must be byte-identical whenever it is rebuilt. Vertices
  // sorted by coordinates, each triangle rotated to start at its smallest index (orientation kept), triangles sorted.
  std::vector<int> order(mesh.vertices.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  auto less = [&](int a, int b) {
    const auto& p = mesh.vertices[a];
    const auto& q = mesh.vertices[b];
    return std::tie(p.x(), p.y(), p.z()) < std::tie(q.x(), q.y(), q.z());
  };
  std::sort(order.begin(), order.end(), less);
  std::vector<int> rank(order.size());
  core::Mesh canonical;
  for (std::size_t i = 0; i < order.size(); ++i) {
    rank[order[i]] = static_cast<int>(i);
    canonical.vertices.push_back(mesh.vertices[order[i]]);
  }
  for (const auto& t : mesh.triangles) {
    Eigen::Vector3i r(rank[t[0]], rank[t[1]], rank[t[2]]);
    while (r[0] > r[1] || r[0] > r[2]) r = Eigen::Vector3i(r[1], r[2], r[0]);
    canonical.triangles.push_back(r);
  }
  std::sort(canonical.triangles.begin(), canonical.triangles.end(), [](const Eigen::Vector3i& a, const Eigen::Vector3i& b) {
    return std::tie(a[0], a[1], a[2]) < std::tie(b[0], b[1], b[2]);
  });
  return canonical;
}

}  // namespace pinch::geom
