// Collision of the open gripper with a pile: all parts as FCL BVHs behind a dynamic AABB-tree broadphase, plus
// the ground plane z = 0 and optional bin walls.
#pragma once
#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include "pinch/core/gripper.h"
#include "pinch/core/mesh.h"
#include "pinch/core/pile.h"

namespace pinch::collide {

/// What blocked a gripper pose: -1 nothing, -2 ground, -3 a bin wall, else the index of the part hit.
constexpr int kFree = -1, kGround = -2, kWall = -3;

using core::BinWalls;

class SceneCollider {
 public:
  /// Every part is the same mesh at its own world pose (mm). Built once per pile; queries are const.
  SceneCollider(const core::Mesh& part, const std::vector<Eigen::Isometry3d>& world_T_parts, const core::GripperSpec& gripper,
                const BinWalls& walls = {});
  ~SceneCollider();

  /// The first obstacle the fully opened gripper at world_T_gripper hits, ignoring part `ignore` (the one being
  /// grasped): kFree, kGround, kWall or a part index.
  int blocker(const Eigen::Isometry3d& world_T_gripper, int ignore) const;

  /// The same for a moved copy of part `index` (for the buried test): does it hit any other part?
  int part_blocker(int index, const Eigen::Isometry3d& world_T_part) const;

  /// Every other part whose true mesh intersects part `index` where it lies, in increasing order.
  std::vector<int> parts_touching(int index) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pinch::collide
