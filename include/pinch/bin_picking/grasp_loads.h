// λ online: each grasp's contact patches found once, then λ for the gravity direction of the part as it lies.
#pragma once
#include <Eigen/Geometry>
#include <vector>

#include "pinch/bin_picking/pick.h"
#include "pinch/core/gripper.h"
#include "pinch/geom/part.h"
#include "pinch/grasp/load_resistance.h"

namespace pinch::bin_picking {

/// The load model of the picks (PickSpec's density, μ, finger force and lift acceleration, the gripper's pad radius)
/// and, per grasp of a set, its pinching line (the midpoint of its two contact centroids and its pinching axis, in
/// the part frame; invalid without contacts on both fingers: λ = 0).
struct GraspLoads {
  grasp::LoadModel model;
  std::vector<grasp::PinchLine> lines;
  /// λ of grasp g when the part lies with world_R_part (world z up, gravity -z) and the robot lifts along +z.
  grasp::LoadResistance in_pile(std::size_t g, const Eigen::Matrix3d& world_R_part) const;
};

/// Contacts of each grasp (T_part_gripper) by the same code as generation, with the soft-finger tolerance ε (mm).
GraspLoads make_grasp_loads(const geom::Part& part, const core::GripperSpec& gripper, double epsilon, const PickSpec& spec,
                            const std::vector<Eigen::Isometry3d>& grasps);

}  // namespace pinch::bin_picking
