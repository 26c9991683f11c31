// Point queries on a closed mesh through CGAL's AABB tree (a CGAL translation unit of its own).
#include "pinch/geom/mesh_queries.h"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Side_of_triangle_mesh.h>

#include "surface_mesh.h"

namespace pinch::geom {

namespace {
using cgal::K;
using cgal::SurfaceMesh;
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
  sm = cgal::to_surface_mesh(closed);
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
