// The format readers behind read_gripper_description: URDF text (urdfdom) and SDF files (sdformat).
#pragma once
#include <filesystem>
#include <string>

#include "pinch/describe/gripper_description.h"

namespace pinch::describe {

/// A regular file there; false, not an exception, for a path the system refuses (too long, not permitted).
inline bool is_file(const std::string& path) {
  std::error_code ec;
  return std::filesystem::is_regular_file(path, ec);
}

GripperDescription read_urdf_text(const std::string& xml, const std::string& file, const PackageMap& packages);
GripperDescription read_sdf_file(const std::string& path, const PackageMap& packages);

}  // namespace pinch::describe
