// FCL shape-versus-BVH queries for the open gripper.
#include "pinch/collide/gripper_collider.h"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/narrowphase/collision.h>

#include "part_bvh.h"

namespace pinch::collide {

struct GripperCollider::Impl {
  std::shared_ptr<fcl::BVHModel<fcl::OBBd>> part;
  std::array<std::shared_ptr<fcl::Boxd>, 3> boxes;
  std::array<Eigen::Vector3d, 3> centres;
};

GripperCollider::GripperCollider(const core::Mesh& part, const core::GripperSpec& gripper) : impl_(new Impl) {
  impl_->part = make_part_bvh(part);
  const auto solids = core::open_gripper_solids(gripper);
  for (int k = 0; k < 3; ++k) {
    impl_->boxes[k] = std::make_shared<fcl::Boxd>(2.0 * solids[k].half_extent);
    impl_->centres[k] = solids[k].centre;
  }
}

GripperCollider::~GripperCollider() = default;
GripperCollider::GripperCollider(GripperCollider&&) noexcept = default;
GripperCollider& GripperCollider::operator=(GripperCollider&&) noexcept = default;

bool GripperCollider::collides(const Eigen::Isometry3d& part_T_gripper) const {
  const fcl::Transform3d identity = fcl::Transform3d::Identity();
  fcl::CollisionRequestd request;  // first contact is enough
  for (int k = 0; k < 3; ++k) {
    fcl::Transform3d tf = part_T_gripper * Eigen::Translation3d(impl_->centres[k]);
    fcl::CollisionResultd result;
    fcl::collide(impl_->boxes[k].get(), tf, impl_->part.get(), identity, request, result);
    if (result.isCollision()) return true;
  }
  return false;
}

}  // namespace pinch::collide
