// Edge topology, shells and divergence-theorem mass properties of a triangle mesh.
#include "pinch/geom/mesh_report.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <numeric>

#include "disjoint_sets.h"

namespace pinch::geom {

namespace {
struct HalfEdge {
  int lo, hi, tri;
  bool forward;  // true when the triangle runs lo -> hi
  bool operator<(const HalfEdge& o) const { return lo != o.lo ? lo < o.lo : hi != o.hi ? hi < o.hi : tri < o.tri; }
};

// boundary, non-manifold and inconsistently wound edges, and the shells (triangles joined by edges)
void count_topology(const core::Mesh& mesh, MeshReport& r) {
  std::vector<HalfEdge> edges;
  edges.reserve(mesh.triangles.size() * 3);
  for (int t = 0; t < r.triangles; ++t)
    for (int k = 0; k < 3; ++k) {
      const int a = mesh.triangles[t][k], b = mesh.triangles[t][(k + 1) % 3];
      edges.push_back({std::min(a, b), std::max(a, b), t, a < b});
    }
  std::sort(edges.begin(), edges.end());
  std::vector<int> parent(r.triangles);
  std::iota(parent.begin(), parent.end(), 0);
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    while (j < edges.size() && edges[j].lo == edges[i].lo && edges[j].hi == edges[i].hi) ++j;
    const std::size_t n = j - i;
    if (n == 1) ++r.boundary_edges;
    if (n > 2) ++r.non_manifold_edges;
    if (n == 2 && edges[i].forward == edges[i + 1].forward) ++r.inconsistent_edges;
    for (std::size_t k = i + 1; k < j; ++k) parent[find_root(parent, edges[k].tri)] = find_root(parent, edges[i].tri);
    i = j;
  }
  for (int t = 0; t < r.triangles; ++t)
    if (find_root(parent, t) == t) ++r.shells;
  r.closed = r.boundary_edges == 0 && r.non_manifold_edges == 0 && r.inconsistent_edges == 0;

}

// volume, centre of mass and surface area from signed tetrahedra; an open mesh's from its signed volume when
// credible, else from its surface centroid; the radii about the centre of mass
void mass_properties(const core::Mesh& mesh, MeshReport& r) {
  // signed tetrahedra about the box centre: small open holes then bias the result little
  const Eigen::Vector3d o = 0.5 * (r.bounds.min + r.bounds.max);
  double vol6 = 0.0;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero(), area_moment = Eigen::Vector3d::Zero();
  for (int t = 0; t < r.triangles; ++t) {
    const auto& f = mesh.triangles[t];
    const Eigen::Vector3d a = mesh.vertices[f[0]] - o, b = mesh.vertices[f[1]] - o, c = mesh.vertices[f[2]] - o;
    const double v6 = a.dot(b.cross(c));
    vol6 += v6;
    moment += v6 * (a + b + c) / 4.0;
    const double area = 0.5 * (b - a).cross(c - a).norm();
    r.surface_area += area;
    area_moment += area * (a + b + c) / 3.0;
  }
  double volume = vol6 / 6.0;
  if (r.closed && volume < 0.0) {
    r.inside_out = true;
    r.warnings.push_back("the mesh is inside out (negative volume); its winding was flipped");
  }
  const Eigen::Vector3d surface_centroid = r.surface_area > 0.0 ? Eigen::Vector3d(o + area_moment / r.surface_area) : o;
  if (r.closed && vol6 != 0.0) {
    r.volume = std::abs(volume);
    r.centre_of_mass = o + moment / vol6;
    r.mass_method = "solid";
  } else {
    const Eigen::Vector3d com = vol6 != 0.0 ? Eigen::Vector3d(o + moment / vol6) : surface_centroid;
    const bool credible = volume > 0.0 && (com.array() >= r.bounds.min.array()).all() &&
                          (com.array() <= r.bounds.max.array()).all();
    r.volume = std::abs(volume);
    r.centre_of_mass = credible ? com : surface_centroid;
    r.mass_method = credible ? "solid-approx" : "surface";
  }
  for (const auto& v : mesh.vertices) r.max_radius = std::max(r.max_radius, (v - r.centre_of_mass).norm());
  double weighted = 0.0;
  for (int t = 0; t < r.triangles; ++t) {
    const auto& f = mesh.triangles[t];
    const Eigen::Vector3d c = (mesh.vertices[f[0]] + mesh.vertices[f[1]] + mesh.vertices[f[2]]) / 3.0;
    weighted += core::face_area(mesh, t) * (c - r.centre_of_mass).norm();
  }
  r.mean_radius_com = r.surface_area > 0.0 ? weighted / r.surface_area : 0.0;

}
}  // namespace

MeshReport analyse_mesh(const core::Mesh& mesh) {
  MeshReport r;
  r.vertices = static_cast<int>(mesh.vertices.size());
  r.triangles = static_cast<int>(mesh.triangles.size());
  r.bounds = core::bounds(mesh);
  count_topology(mesh, r);
  mass_properties(mesh, r);
  if (!r.closed) {
    std::string w = "open or non-manifold mesh: " + std::to_string(r.boundary_edges) + " boundary, " +
                    std::to_string(r.non_manifold_edges) + " non-manifold, " + std::to_string(r.inconsistent_edges) +
                    " inconsistently wound edges in " + std::to_string(r.shells) + " shell(s); mass properties are " +
                    (r.mass_method == "solid-approx" ? "approximate (signed volume of the open surface)"
                                                     : "from the surface centroid");
    r.warnings.push_back(w);
  }
  if (r.volume <= 1e-9 * std::pow(std::max(r.bounds.diagonal(), 1e-9), 3))
    r.warnings.push_back("the part has no volume (flat or degenerate)");
  return r;
}

}  // namespace pinch::geom
