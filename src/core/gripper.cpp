// Solids and grasp region of the parallel-jaw gripper, in the gripper frame.
#include "pinch/core/gripper.h"

#include <algorithm>
#include <cmath>

namespace pinch::core {

std::array<GripperBox, 3> open_gripper_solids(const GripperSpec& g) {
  const double z_tip = g.insertion_depth;
  const double z_root = z_tip - g.finger_length;
  const double fx = 0.5 * g.max_opening + 0.5 * g.finger_thickness;
  const Eigen::Vector3d finger_half(0.5 * g.finger_thickness, 0.5 * g.finger_width, 0.5 * g.finger_length);
  GripperBox f1{{-fx, 0.0, 0.5 * (z_tip + z_root)}, finger_half};
  GripperBox f2{{fx, 0.0, 0.5 * (z_tip + z_root)}, finger_half};
  GripperBox palm{{0.0, 0.0, z_root - 0.5 * g.palm_height},
                  {0.5 * g.palm_width, 0.5 * g.palm_depth, 0.5 * g.palm_height}};
  return {f1, f2, palm};
}

GraspRegion grasp_region(const GripperSpec& g) {
  return {-0.5 * g.max_opening, 0.5 * g.max_opening, g.insertion_depth - g.pad_length, g.insertion_depth};
}

double grasp_region_radius(const GripperSpec& g) {
  const GraspRegion r = grasp_region(g);
  const double z = std::max(std::abs(r.z_min), std::abs(r.z_max));
  return std::hypot(0.5 * g.max_opening, z);
}

}  // namespace pinch::core
