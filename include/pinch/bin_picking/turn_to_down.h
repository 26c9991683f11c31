// A grasp turned online toward a straight-down pick: the gripper's pose between the set's grid samples (beyond the paper).
#pragma once
#include <Eigen/Geometry>

namespace pinch::bin_picking {

/// How far a grasp may be turned from its sampled pose: one to two of the angular steps Δθ = Δφ = Δd / R of the sets
/// Pinch makes with the default Δd (0.25 rad on the CAD con-rod, 0.3 to 0.4 on small parts). Its contacts and λ are
/// found again where it is turned to; its r is the sampled grasp's, whose neighbourhood reaches one step. Turned
/// further, the clearings of the real parts' quick start (docs/picks.md) empty no more of their bins.
inline constexpr double kMostTurnToDown = 0.5;  // rad

/// `world_T_gripper` (approach a = z, pinching axis p = x, world z up) turned about the world point `pivot` toward
/// the pose whose approach is straight down and whose pinching axis is p made horizontal, by at most `most_turn`
/// rad (the rotation's angle). The same pose when p is within 0.1 rad of vertical (no horizontal p is near) or the
/// pose is already that one. Turning about the pinching line's origin keeps the pads where they press.
Eigen::Isometry3d turned_toward_down(const Eigen::Isometry3d& world_T_gripper, const Eigen::Vector3d& pivot, double most_turn);

}  // namespace pinch::bin_picking
