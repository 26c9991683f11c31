// The true-mesh interpenetration of two parts of a pile: how deep the deepest vertex of one lies inside the other.
#pragma once
#include <Eigen/Geometry>
#include <vector>

#include "pinch/collide/scene_collider.h"
#include "pinch/core/mesh.h"
#include "pinch/geom/mesh_queries.h"

namespace pinch::bin_picking {

/// Built once per part mesh (closed: the part's solid); depth() is const and cheap: FCL finds the intersecting
/// triangle pairs, and only the vertices the intersection cuts off are tested (BVH queries, not every vertex).
class PenetrationGauge {
 public:
  explicit PenetrationGauge(const core::Mesh& mesh);
  /// mm: the deepest vertex of part a inside part b or of b inside a, as its distance to the other's surface;
  /// 0 when they do not intersect. `scene` holds the parts at `poses` (world frame).
  double depth(const collide::SceneCollider& scene, const std::vector<Eigen::Isometry3d>& poses, int a, int b) const;

 private:
  const core::Mesh& mesh_;
  geom::MeshQueries queries_;
  std::vector<int> first_, triangles_;  // vertex v's triangles are triangles_[first_[v] .. first_[v + 1])
};

}  // namespace pinch::bin_picking
