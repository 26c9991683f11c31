// One grasp at an arbitrary pose (a nominal grasp, a grasp picked in the studio) through the same collision,
// contact and quality code as the dense sampler.
#pragma once
#include <vector>

#include "pinch/core/gripper.h"
#include "pinch/core/params.h"
#include "pinch/geom/part.h"
#include "pinch/grasp/quality.h"

namespace pinch::grasp {

struct SingleGrasp {
  core::GraspStatus status = core::GraspStatus::kEmpty;
  std::vector<core::Contact> contacts;
  Quality quality;
};

/// pose = T_part_gripper.
SingleGrasp evaluate_grasp(const geom::Part& part, const core::GripperSpec& gripper, const core::Params& params,
                           const Eigen::Isometry3d& pose);

}  // namespace pinch::grasp
