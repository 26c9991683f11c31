// Nominal grasps {N}: hand-placed grasps written as grasp point, approach and pinching direction in the part frame.
#pragma once
#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace pinch::io {

struct NominalGraspEntry {
  std::string name;
  Eigen::Vector3d point;     ///< grasp point (gripper frame origin), mm, part frame
  Eigen::Vector3d approach;  ///< a, unit
  Eigen::Vector3d pinch;     ///< p, unit, perpendicular to a
  /// T_part_gripper: x = p, z = a, y = a x p.
  Eigen::Isometry3d pose() const;
};

/// Reads {"format":"pinch-nominal-grasps","version":1,"units":"mm","frame":"part","grasps":[...]}; checks that
/// each approach and pinch is non-zero and perpendicular (within 1e-3 after normalising).
std::vector<NominalGraspEntry> read_nominal_grasps(const std::string& path);
/// The text of a JSON array of such grasps (a nominal file's "grasps", a studio session's "nominal"), checked the
/// same way; `field` names the array in errors.
std::vector<NominalGraspEntry> parse_nominal_grasps(const std::string& array_text, const std::string& file, const std::string& field,
                                                     bool allow_empty);
void write_nominal_grasps(const std::string& path, const std::vector<NominalGraspEntry>& grasps, const std::string& part_file);

}  // namespace pinch::io
