// Solids and grasp region of the parallel-jaw gripper, in the gripper frame.
#include "pinch/core/gripper.h"

#include <algorithm>
#include <cmath>

namespace pinch::core {

std::array<GripperBox, 3> open_gripper_solids(const GripperSpec& g) {
  if (g.meshes) {  // the meshes' bounding boxes
    std::array<GripperBox, 3> out;
    for (int k = 0; k < 3; ++k) {
      const Bounds b = bounds(g.meshes->solids[k]);
      out[k] = {0.5 * (b.min + b.max), 0.5 * b.size()};
    }
    return out;
  }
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
  GraspRegion r{-0.5 * g.max_opening, 0.5 * g.max_opening, g.insertion_depth - g.pad_length, g.insertion_depth};
  if (g.meshes && !g.meshes->pad_path.empty()) r.pad_path = &g.meshes->pad_path;
  return r;
}

double pad_shift(const GraspRegion& r, double gap) {
  if (!r.pad_path || r.pad_path->empty()) return 0.0;
  const auto& p = *r.pad_path;  // gap decreasing
  if (gap >= p.front()[0]) return p.front()[1];
  for (std::size_t i = 1; i < p.size(); ++i)
    if (gap >= p[i][0]) {
      const double t = (p[i - 1][0] - gap) / std::max(p[i - 1][0] - p[i][0], 1e-12);
      return p[i - 1][1] + t * (p[i][1] - p[i - 1][1]);
    }
  return p.back()[1];
}

double grasp_region_radius(const GripperSpec& g) {
  const GraspRegion r = grasp_region(g);
  double reach = 0.0;  // a linkage hand's pads travel along z as they close
  if (r.pad_path)
    for (const auto& p : *r.pad_path) reach = std::max(reach, std::abs(p[1]));
  const double z = std::max(std::abs(r.z_min), std::abs(r.z_max)) + reach;
  return std::hypot(0.5 * g.max_opening, z);
}

}  // namespace pinch::core
