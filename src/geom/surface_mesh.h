// CGAL's Surface_mesh and Pinch's core::Mesh, each made from the other, for the translation units that include CGAL.
#pragma once

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <array>
#include <vector>

#include "pinch/core/mesh.h"

namespace pinch::geom::cgal {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using SurfaceMesh = CGAL::Surface_mesh<Point>;

/// Every vertex in the mesh's order (a vertex keeps its index), then every triangle; a triangle that would make
/// the surface non-manifold is not added (CGAL refuses it).
inline SurfaceMesh to_surface_mesh(const core::Mesh& m) {
  SurfaceMesh sm;
  for (const auto& v : m.vertices) sm.add_vertex(Point(v.x(), v.y(), v.z()));
  for (const auto& t : m.triangles)
    sm.add_face(SurfaceMesh::Vertex_index(t[0]), SurfaceMesh::Vertex_index(t[1]), SurfaceMesh::Vertex_index(t[2]));
  return sm;
}

/// Only the listed triangles, with the vertices they use in the order of first use.
inline SurfaceMesh to_surface_mesh(const core::Mesh& m, const std::vector<int>& faces) {
  SurfaceMesh sm;
  std::vector<int> index(m.vertices.size(), -1);
  for (int f : faces) {
    std::array<SurfaceMesh::Vertex_index, 3> v;
    for (int k = 0; k < 3; ++k) {
      int& i = index[m.triangles[f][k]];
      if (i < 0) {
        const Eigen::Vector3d& p = m.vertices[m.triangles[f][k]];
        i = static_cast<int>(sm.add_vertex(Point(p.x(), p.y(), p.z())));
      }
      v[k] = SurfaceMesh::Vertex_index(i);
    }
    sm.add_face(v[0], v[1], v[2]);
  }
  return sm;
}

/// The faces of `sm` as triangles (of a larger face, its first three corners): every vertex in the surface's order.
inline core::Mesh to_mesh(const SurfaceMesh& sm) {
  core::Mesh m;
  std::vector<int> index(sm.number_of_vertices() + sm.number_of_removed_vertices(), -1);
  for (auto v : sm.vertices()) {
    index[v.idx()] = static_cast<int>(m.vertices.size());
    m.vertices.emplace_back(sm.point(v).x(), sm.point(v).y(), sm.point(v).z());
  }
  for (auto f : sm.faces()) {
    Eigen::Vector3i t;
    int k = 0;
    for (auto v : CGAL::vertices_around_face(sm.halfedge(f), sm))
      if (k < 3) t[k++] = index[v.idx()];
    if (k == 3) m.triangles.push_back(t);
  }
  return m;
}

/// Only the faces for which keep(face) holds, as to_mesh above, with the vertices they use in the order of first use.
template <class Keep>
core::Mesh to_mesh(const SurfaceMesh& sm, Keep keep) {
  core::Mesh m;
  std::vector<int> index(sm.number_of_vertices() + sm.number_of_removed_vertices(), -1);
  for (auto f : sm.faces()) {
    if (!keep(f)) continue;
    Eigen::Vector3i t;
    int k = 0;
    for (auto v : CGAL::vertices_around_face(sm.halfedge(f), sm)) {
      if (k == 3) break;
      int& i = index[v.idx()];
      if (i < 0) {
        i = static_cast<int>(m.vertices.size());
        m.vertices.emplace_back(sm.point(v).x(), sm.point(v).y(), sm.point(v).z());
      }
      t[k++] = i;
    }
    if (k == 3) m.triangles.push_back(t);
  }
  return m;
}

inline K::Triangle_3 triangle(const SurfaceMesh& sm, SurfaceMesh::Face_index f) {
  auto h = sm.halfedge(f);
  return {sm.point(sm.source(h)), sm.point(sm.target(h)), sm.point(sm.target(sm.next(h)))};
}

}  // namespace pinch::geom::cgal
