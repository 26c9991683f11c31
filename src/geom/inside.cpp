// Winding inside test: rays in three skew directions, each crossing counted by the shared ray-triangle test with
// the sign of the face it crosses (+1 leaving the solid, -1 entering).
#include "pinch/geom/inside.h"

#include <Eigen/Geometry>

#include "pinch/geom/ray.h"

namespace pinch::geom {

namespace {
// the winding number along the ray: exits minus entries. A closed shell wound outwards counts 1 for a point
// inside it, so shells that cross each other (an assembly exported as interpenetrating bodies) count 2 where they
// overlap, where parity would call the overlap outside; coincident faces of opposite winding cancel.
int winding(const core::Mesh& mesh, const Eigen::Vector3d& p, const Eigen::Vector3d& dir) {
  int count = 0;
  for (const auto& f : mesh.triangles) {
    const Eigen::Vector3d &a = mesh.vertices[f[0]], &b = mesh.vertices[f[1]], &c = mesh.vertices[f[2]];
    const auto t = ray_triangle(p, dir, a, b, c);
    if (t && *t > 0.0) count += (b - a).cross(c - a).dot(dir) > 0 ? 1 : -1;
  }
  return count;
}
}  // namespace

bool is_inside(const core::Mesh& mesh, const Eigen::Vector3d& p) {
  static const Eigen::Vector3d dirs[3] = {Eigen::Vector3d(0.8017, 0.4512, 0.3921).normalized(),
                                          Eigen::Vector3d(-0.3127, 0.8841, -0.3471).normalized(),
                                          Eigen::Vector3d(0.2213, -0.4179, 0.8812).normalized()};
  int votes = 0;
  for (const auto& d : dirs) votes += winding(mesh, p, d) != 0;
  return votes >= 2;
}

}  // namespace pinch::geom
