// FCL shape-versus-BVH queries for the open gripper.
#include "pinch/collide/gripper_collider.h"

#include "part_bvh.h"

namespace pinch::collide {

struct GripperCollider::Impl {
  std::shared_ptr<fcl::BVHModel<fcl::OBBd>> part;
  GripperSolids solids;
};

GripperCollider::GripperCollider(const core::Mesh& part, const core::GripperSpec& gripper) : impl_(new Impl) {
  impl_->part = make_part_bvh(part);
  impl_->solids = make_gripper_solids(gripper);
}

GripperCollider::~GripperCollider() = default;
GripperCollider::GripperCollider(GripperCollider&&) noexcept = default;
GripperCollider& GripperCollider::operator=(GripperCollider&&) noexcept = default;

bool GripperCollider::collides(const Eigen::Isometry3d& part_T_gripper) const {
  const fcl::Transform3d identity = fcl::Transform3d::Identity();
  fcl::CollisionRequestd request;  // first contact is enough
  for (int k = 0; k < 3; ++k) {
    fcl::Transform3d tf = part_T_gripper * Eigen::Translation3d(impl_->solids.offsets[k]);
    fcl::CollisionResultd result;
    fcl::collide(impl_->solids.shapes[k].get(), tf, impl_->part.get(), identity, request, result);
    if (result.isCollision()) return true;
  }
  return false;
}

}  // namespace pinch::collide
