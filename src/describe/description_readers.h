// The format readers behind read_gripper_description: URDF text (urdfdom) and SDF files (sdformat).
#pragma once
#include <string>

#include "pinch/describe/gripper_description.h"

namespace pinch::describe {

GripperDescription read_urdf_text(const std::string& xml, const std::string& file, const PackageMap& packages);
GripperDescription read_sdf_file(const std::string& path, const PackageMap& packages);

}  // namespace pinch::describe
