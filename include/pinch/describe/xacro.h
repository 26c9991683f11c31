// Our own expander of the xacro subset robot descriptions use (xacro is not in Debian): properties, args, ${}
// expressions, macros with defaults and blocks, if/unless, includes, and $(find pkg) through a package map.
#pragma once
#include <map>
#include <string>

namespace pinch::describe {

/// ROS package name -> its folder: `$(find pkg)` and `package://pkg/...` resolve through it. A key may also be a
/// package and a folder inside it ("drake_models/wsg_50_description"): the longest key that fits is used.
using PackageMap = std::map<std::string, std::string>;

/// `package://pkg/rest`, `file://path`, an absolute path or one relative to `base_dir`, as a file path. Throws
/// core::InputError naming `file` and `uri` for a package the map does not have.
std::string resolve_uri(const std::string& uri, const PackageMap& packages, const std::string& base_dir,
                        const std::string& file);

/// The URDF text `path` expands to, with `args` for its xacro:arg. Throws core::InputError naming the file and the
/// element for what it cannot expand: an undefined name or macro, a bad expression, a missing include, a macro
/// that calls itself without end, an unknown xacro element.
std::string expand_xacro(const std::string& path, const PackageMap& packages, const std::map<std::string, std::string>& args = {});

}  // namespace pinch::describe
