// Point queries on a closed mesh through CGAL's AABB tree (a CGAL translation unit of its own).
#include "pinch/geom/mesh_queries.h"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>

namespace pinch::geom {

namespace {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using SurfaceMesh = CGAL::Surface_mesh<K::Point_3>;
using Primitive = CGAL::AABB_face_graph_triangle_primitive<SurfaceMesh>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;
using Side = CGAL::Side_of_triangle_mesh<SurfaceMesh, K>;
}  // namespace

struct MeshQueries::Impl {
  SurfaceMesh mesh;
  Tree tree;
  std::unique_ptr<Side> side;
};

MeshQueries::MeshQueries(const core::Mesh& closed) : impl_(new Impl) {
  auto& sm = impl_->mesh;
  for (const auto& v : closed.vertices) sm.add_vertex(K::Point_3(v.x(), v.y(), v.z()));
  for (const auto& t : closed.triangles)
    sm.add_face(SurfaceMesh::Vertex_index(t[0]), SurfaceMesh::Vertex_index(t[1]), SurfaceMesh::Vertex_index(t[2]));
  impl_->tree.insert(faces(sm).first, faces(sm).second, sm);
  impl_->tree.accelerate_distance_queries();
  impl_->side = std::make_unique<Side>(impl_->tree);
}

MeshQueries::~MeshQueries() = default;

bool MeshQueries::inside(const Eigen::Vector3d& p) const {
  return (*impl_->side)(K::Point_3(p.x(), p.y(), p.z())) == CGAL::ON_BOUNDED_SIDE;
}

double MeshQueries::distance(const Eigen::Vector3d& p) const {
  return std::sqrt(impl_->tree.squared_distance(K::Point_3(p.x(), p.y(), p.z())));
}

}  // namespace pinch::geom
