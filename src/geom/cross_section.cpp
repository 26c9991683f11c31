// Triangle-plane slicing, segment clipping and near-triangle queries.
#include "pinch/geom/cross_section.h"

#include <algorithm>
#include <cmath>

namespace pinch::geom {

void slice_plane(const core::Mesh& mesh, const std::vector<int>& candidates, const Eigen::Isometry3d& frame,
                 std::vector<SectionSegment>& out) {
  const Eigen::Matrix3d R = frame.linear();
  const Eigen::Vector3d o = frame.translation();
  const Eigen::Vector3d ex = R.col(0), ey = R.col(1), ez = R.col(2);
  for (int t : candidates) {
    const auto& f = mesh.triangles[t];
    Eigen::Vector3d v[3];
    double y[3];
    bool above[3];
    for (int k = 0; k < 3; ++k) {
      v[k] = mesh.vertices[f[k]] - o;
      y[k] = v[k].dot(ey);
      above[k] = y[k] >= 0.0;
    }
    if (above[0] == above[1] && above[1] == above[2]) continue;
    Eigen::Vector2d pts[2];
    int n = 0;
    for (int k = 0; k < 3 && n < 2; ++k) {
      const int j = (k + 1) % 3;
      if (above[k] == above[j]) continue;
      const double s = y[k] / (y[k] - y[j]);
      const Eigen::Vector3d p = v[k] + s * (v[j] - v[k]);
      pts[n++] = Eigen::Vector2d(p.dot(ex), p.dot(ez));
    }
    if (n == 2) out.push_back({pts[0], pts[1], t});
  }
}

bool clip_to_box(Eigen::Vector2d& a, Eigen::Vector2d& b, double x0, double x1, double z0, double z1) {
  double t0 = 0.0, t1 = 1.0;
  const Eigen::Vector2d d = b - a;
  const double p[4] = {-d.x(), d.x(), -d.y(), d.y()};
  const double q[4] = {a.x() - x0, x1 - a.x(), a.y() - z0, z1 - a.y()};
  for (int k = 0; k < 4; ++k) {
    if (p[k] == 0.0) {
      if (q[k] < 0.0) return false;
      continue;
    }
    const double r = q[k] / p[k];
    if (p[k] < 0.0) t0 = std::max(t0, r);
    else t1 = std::min(t1, r);
    if (t0 > t1) return false;
  }
  const Eigen::Vector2d a0 = a;
  a = a0 + t0 * d;
  b = a0 + t1 * d;
  return true;
}

TriangleBall triangle_ball(const core::Mesh& mesh, int t) {
  const auto& f = mesh.triangles[t];
  const Eigen::Vector3d c = (mesh.vertices[f[0]] + mesh.vertices[f[1]] + mesh.vertices[f[2]]) / 3.0;
  double r = 0.0;
  for (int k = 0; k < 3; ++k) r = std::max(r, (mesh.vertices[f[k]] - c).norm());
  return {c, r};
}

std::vector<int> triangles_near(const core::Mesh& mesh, const Eigen::Vector3d& centre, double radius) {
  std::vector<int> out;
  for (int t = 0; t < static_cast<int>(mesh.triangles.size()); ++t) {
    const TriangleBall b = triangle_ball(mesh, t);
    if ((b.c - centre).norm() <= radius + b.r) out.push_back(t);
  }
  return out;
}

}  // namespace pinch::geom
