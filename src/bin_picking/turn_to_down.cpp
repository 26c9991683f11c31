// The turn of a gripper pose toward a straight-down pick with a horizontal pinching axis (turn_to_down.h).
#include "pinch/bin_picking/turn_to_down.h"

#include <cmath>

namespace pinch::bin_picking {

Eigen::Isometry3d turned_toward_down(const Eigen::Isometry3d& world_T_gripper, const Eigen::Vector3d& pivot, double most_turn) {
  const Eigen::Matrix3d R = world_T_gripper.linear();
  Eigen::Vector3d p = R.col(0);
  p.z() = 0.0;
  if (p.norm() < std::sin(0.1)) return world_T_gripper;
  p.normalize();
  const Eigen::Vector3d a(0, 0, -1);
  Eigen::Matrix3d target;
  target << p, a.cross(p), a;  // columns: pinching axis, third axis (right-handed: y = z × x), approach
  Eigen::AngleAxisd turn(target * R.transpose());
  if (turn.angle() < 1e-12) return world_T_gripper;
  if (turn.angle() > most_turn) turn.angle() = most_turn;
  Eigen::Isometry3d out = world_T_gripper;
  out.linear() = turn.toRotationMatrix() * R;
  out.translation() = pivot + turn.toRotationMatrix() * (world_T_gripper.translation() - pivot);
  return out;
}

}  // namespace pinch::bin_picking
