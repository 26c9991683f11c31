// Mean surface-to-skeleton distance.
#include "pinch/geom/average_radius.h"

namespace pinch::geom {

double mean_surface_distance(const core::Mesh& mesh, const core::Skeleton& skeleton) {
  double area = 0.0, weighted = 0.0;
  for (int t = 0; t < static_cast<int>(mesh.triangles.size()); ++t) {
    const auto& f = mesh.triangles[t];
    const Eigen::Vector3d c = (mesh.vertices[f[0]] + mesh.vertices[f[1]] + mesh.vertices[f[2]]) / 3.0;
    const double a = core::face_area(mesh, t);
    area += a;
    weighted += a * core::distance_to_skeleton(skeleton, c);
  }
  return area > 0.0 ? weighted / area : 0.0;
}

}  // namespace pinch::geom
