// The true-mesh interpenetration of two parts of a pile: how deep the deepest vertex of one lies inside the other.
#pragma once
#include <Eigen/Geometry>
#include <memory>
#include <mutex>
#include <vector>

#include "pinch/collide/scene_collider.h"
#include "pinch/core/mesh.h"
#include "pinch/geom/mesh_queries.h"

namespace pinch::bin_picking {

/// Built once per part mesh (closed: the part's solid); depth() is const and cheap: FCL finds the intersecting
/// triangle pairs, and only the vertices the intersection cuts off are tested (BVH queries, not every vertex).
/// Its trees are built at the first depth(): a pick or a rating never asks, and on a scan's millions of triangles
/// they take seconds.
class PenetrationGauge {
 public:
  explicit PenetrationGauge(const core::Mesh& mesh);
  /// mm: the deepest vertex of part a inside part b or of b inside a, as its distance to the other's surface;
  /// 0 when they do not intersect. `scene` holds the parts at `poses` (world frame).
  double depth(const collide::SceneCollider& scene, const std::vector<Eigen::Isometry3d>& poses, int a, int b) const;

 private:
  struct Trees {
    explicit Trees(const core::Mesh& mesh);
    geom::MeshQueries queries;
    std::vector<int> first, triangles;  // vertex v's triangles are triangles[first[v] .. first[v + 1])
  };
  const Trees& trees() const;
  const core::Mesh& mesh_;
  mutable std::once_flag built_;
  mutable std::unique_ptr<const Trees> trees_;
};

}  // namespace pinch::bin_picking
