// Parity inside test: rays in three skew directions, each crossing counted by the shared ray-triangle test.
#include "pinch/geom/inside.h"

#include "pinch/geom/ray.h"

namespace pinch::geom {

namespace {
int crossings(const core::Mesh& mesh, const Eigen::Vector3d& p, const Eigen::Vector3d& dir) {
  int count = 0;
  for (const auto& f : mesh.triangles) {
    const auto t = ray_triangle(p, dir, mesh.vertices[f[0]], mesh.vertices[f[1]], mesh.vertices[f[2]]);
    if (t && *t > 0.0) ++count;
  }
  return count;
}
}  // namespace

bool is_inside(const core::Mesh& mesh, const Eigen::Vector3d& p) {
  static const Eigen::Vector3d dirs[3] = {Eigen::Vector3d(0.8017, 0.4512, 0.3921).normalized(),
                                          Eigen::Vector3d(-0.3127, 0.8841, -0.3471).normalized(),
                                          Eigen::Vector3d(0.2213, -0.4179, 0.8812).normalized()};
  int votes = 0;
  for (const auto& d : dirs) votes += crossings(mesh, p, d) % 2;
  return votes >= 2;
}

}  // namespace pinch::geom
