// Small per-triangle helpers on core::Mesh.
#include "pinch/core/mesh.h"

#include <Eigen/Geometry>

namespace pinch::core {

Eigen::Vector3d face_normal(const Mesh& mesh, int t) {
  const auto& f = mesh.triangles[t];
  const Eigen::Vector3d n = (mesh.vertices[f[1]] - mesh.vertices[f[0]]).cross(mesh.vertices[f[2]] - mesh.vertices[f[0]]);
  const double len = n.norm();
  return len > 0.0 ? Eigen::Vector3d(n / len) : Eigen::Vector3d::Zero();
}

double face_area(const Mesh& mesh, int t) {
  const auto& f = mesh.triangles[t];
  return 0.5 * (mesh.vertices[f[1]] - mesh.vertices[f[0]]).cross(mesh.vertices[f[2]] - mesh.vertices[f[0]]).norm();
}

Bounds bounds(const Mesh& mesh) {
  Bounds b;
  for (const auto& v : mesh.vertices) {
    b.min = b.min.cwiseMin(v);
    b.max = b.max.cwiseMax(v);
  }
  return b;
}

}  // namespace pinch::core
