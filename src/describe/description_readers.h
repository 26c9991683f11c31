// The format readers behind read_gripper_description: URDF text (urdfdom) and SDF files (sdformat).
#pragma once
#include <filesystem>
#include <string>

#include "pinch/describe/gripper_description.h"

namespace pinch::describe {

/// The most links a hand description may have: real hands have tens; a description with hundreds is not a hand,
/// and refusing it at once spares sdformat, whose parse time grows faster than the links, a hostile file.
constexpr std::size_t kMaxDescriptionLinks = 200;

/// Refuses a description of more than kMaxDescriptionLinks links, counted as "<link" tags in its text.
void check_link_count(const std::string& xml, const std::string& file);

/// A regular file there; false, not an exception, for a path the system refuses (too long, not permitted).
inline bool is_file(const std::string& path) {
  std::error_code ec;
  return std::filesystem::is_regular_file(path, ec);
}

GripperDescription read_urdf_text(const std::string& xml, const std::string& file, const PackageMap& packages);
GripperDescription read_sdf_file(const std::string& path, const PackageMap& packages);

}  // namespace pinch::describe
