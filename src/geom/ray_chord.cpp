// Ray-mesh chords by the shared ray-triangle test over every triangle (clicks and node repair: a few rays, no BVH needed).
#include "pinch/geom/ray_chord.h"

#include "pinch/geom/inside.h"
#include "pinch/geom/ray.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <vector>

namespace pinch::geom {

std::optional<Eigen::Vector3d> chord_midpoint(const core::Mesh& mesh, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  std::vector<double> hits;
  for (const auto& f : mesh.triangles) {
    const auto t = ray_triangle(o, d, mesh.vertices[f[0]], mesh.vertices[f[1]], mesh.vertices[f[2]]);
    if (t && *t > 0) hits.push_back(*t);
  }
  if (hits.empty()) return std::nullopt;
  std::sort(hits.begin(), hits.end());
  // hits on a shared edge come twice: skip near-duplicates to find the exit
  std::size_t exit = 1;
  while (exit < hits.size() && hits[exit] - hits[0] < 1e-6) ++exit;
  const double t = exit < hits.size() ? (hits[0] + hits[exit]) / 2 : hits[0];
  return o + d * t;
}

std::optional<Eigen::Vector3d> move_inside(const core::Mesh& mesh, const Eigen::Vector3d& p) {
  if (is_inside(mesh, p)) return p;
  if (mesh.vertices.empty()) return std::nullopt;
  std::size_t best = 0;
  for (std::size_t i = 1; i < mesh.vertices.size(); ++i)
    if ((mesh.vertices[i] - p).squaredNorm() < (mesh.vertices[best] - p).squaredNorm()) best = i;
  Eigen::Vector3d n = Eigen::Vector3d::Zero();  // area-weighted normal of the faces around it
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k)
      if (static_cast<std::size_t>(mesh.triangles[t][k]) == best) n += face_normal(mesh, static_cast<int>(t)) * face_area(mesh, static_cast<int>(t));
  if (n.norm() <= 0) return std::nullopt;
  n.normalize();
  const double step = 1e-3 * bounds(mesh).diagonal();
  const auto q = chord_midpoint(mesh, mesh.vertices[best] + n * step, -n);
  if (q && is_inside(mesh, *q)) return q;
  return std::nullopt;
}

}  // namespace pinch::geom
