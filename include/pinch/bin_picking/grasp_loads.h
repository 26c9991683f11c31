// λ online: each grasp's contact patches found once, then λ for the gravity direction of the part as it lies.
#pragma once
#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include "pinch/bin_picking/pick.h"
#include "pinch/core/gripper.h"
#include "pinch/geom/part.h"
#include "pinch/geom/triangle_index.h"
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
  /// The same for a pinching line of the part's own (line_at).
  grasp::LoadResistance in_pile(const grasp::PinchLine& line, const Eigen::Matrix3d& world_R_part) const;

  /// The pinching line of the gripper at `part_T_gripper`, from the part's mesh as generation finds it (invalid
  /// without contacts on both fingers): a grasp turned in the pile (turn_to_down.h) presses where this says.
  grasp::PinchLine line_at(const Eigen::Isometry3d& part_T_gripper) const;

  /// What line_at needs: the part's triangles (the part's mesh must outlive this), the gripper and ε (mm).
  std::shared_ptr<const geom::TriangleIndex> triangles;
  core::GripperSpec gripper;
  double epsilon = 0.0;
};

/// Contacts of each grasp (T_part_gripper) by the same code as generation, with the soft-finger tolerance ε (mm), on
/// `threads` threads (0: one per core); the answer does not depend on them.
GraspLoads make_grasp_loads(const geom::Part& part, const core::GripperSpec& gripper, double epsilon, const PickSpec& spec,
                            const std::vector<Eigen::Isometry3d>& grasps, int threads = 0);

}  // namespace pinch::bin_picking
