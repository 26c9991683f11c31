// Collision of the fully opened gripper with a part, through FCL (the part as an OBBRSS BVH, the gripper as boxes).
#pragma once
#include <Eigen/Geometry>
#include <memory>

#include "pinch/core/gripper.h"
#include "pinch/core/mesh.h"

namespace pinch::collide {

/// Built once per part; collides() is const and safe to call from many threads at once.
class GripperCollider {
 public:
  GripperCollider(const core::Mesh& part, const core::GripperSpec& gripper);
  ~GripperCollider();
  GripperCollider(GripperCollider&&) noexcept;
  GripperCollider& operator=(GripperCollider&&) noexcept;

  /// True when a finger or the palm of the fully opened gripper, placed at `part_T_gripper` (gripper frame in the
  /// part frame), intersects the part's surface.
  bool collides(const Eigen::Isometry3d& part_T_gripper) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pinch::collide
