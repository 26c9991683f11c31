// A part's triangles in an axis-aligned box tree (part frame), and the exact test of a solid box against them: the
// question the online stage asks hundreds of thousands of times per pile, answered without a general narrow phase.
#pragma once
#include <Eigen/Geometry>
#include <array>
#include <vector>

#include "pinch/core/mesh.h"

namespace pinch::collide {

class TriangleTree {
 public:
  explicit TriangleTree(const core::Mesh& mesh);

  /// Does the solid box centred at part_T_box's origin, along its axes, with half extents `half`, meet a triangle
  /// of the mesh? Touching counts. As FCL's box-against-mesh test, a box wholly inside a closed mesh without
  /// crossing its surface does not meet it.
  bool meets_box(const Eigen::Isometry3d& part_T_box, const Eigen::Vector3d& half) const;

 private:
  struct Node {
    Eigen::Vector3d centre, half;  ///< its triangles' bounding box
    int first = 0, count = 0;      ///< a leaf's triangles: tris_[first, first + count)
    int right = -1;                ///< an inner node's second child; its first child follows it
  };
  int build(int first, int count);
  std::vector<Node> nodes_;
  std::vector<std::array<Eigen::Vector3d, 3>> tris_;
};

}  // namespace pinch::collide
