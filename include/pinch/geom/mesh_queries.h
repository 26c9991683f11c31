// Fast point queries on a closed mesh: inside or not, and the distance to its surface (CGAL's AABB tree).
#pragma once
#include <Eigen/Core>
#include <memory>

#include "pinch/core/mesh.h"

namespace pinch::geom {

/// Built once for a closed, consistently wound mesh (a part's solid), then queried from any thread (const).
class MeshQueries {
 public:
  explicit MeshQueries(const core::Mesh& closed);
  ~MeshQueries();
  MeshQueries(const MeshQueries&) = delete;
  MeshQueries& operator=(const MeshQueries&) = delete;

  /// True when p (mesh frame, mm) is strictly inside the solid (CGAL's Side_of_triangle_mesh); on the surface is not.
  bool inside(const Eigen::Vector3d& p) const;
  /// Distance (mm) from p to the nearest point of the surface.
  double distance(const Eigen::Vector3d& p) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pinch::geom
