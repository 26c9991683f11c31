// A robot hand as its maker describes it (URDF, xacro or SDF): links with their collision and visual geometry, and
// the joints between them, in mm, with the forward kinematics that poses every link for given joint values.
#pragma once
#include <Eigen/Geometry>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "pinch/describe/xacro.h"

namespace pinch::describe {

/// One collision or visual element of a link: a mesh file (with the description's scale) or a primitive.
struct LinkGeometry {
  enum class Kind { kMesh, kBox, kCylinder, kSphere };
  Kind kind = Kind::kMesh;
  std::string name;                            ///< the element's name attribute ("" when it has none)
  std::string mesh;                            ///< kMesh: the resolved file path
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();  ///< kMesh: the description's scale (mesh units to metres)
  Eigen::Vector3d size = Eigen::Vector3d::Zero();   ///< mm: box sides; cylinder radius, length, 0; sphere radius
  Eigen::Isometry3d link_T_geometry = Eigen::Isometry3d::Identity();  ///< mm
};

struct DescribedLink {
  std::string name;
  std::vector<LinkGeometry> collisions, visuals;
};

struct DescribedJoint {
  enum class Type { kFixed, kPrismatic, kRevolute, kOther };
  std::string name, parent, child;
  Type type = Type::kFixed;
  /// the joint frame in the parent link's frame at q = 0, and the child link's frame in the joint frame (identity
  /// in URDF; in SDF the joint's own pose), mm
  Eigen::Isometry3d parent_T_joint = Eigen::Isometry3d::Identity(), joint_T_child = Eigen::Isometry3d::Identity();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();  ///< unit, in the joint frame
  double lower = 0.0, upper = 0.0;                  ///< mm (prismatic) or rad (revolute)
  struct Mimic {
    std::string joint;
    double multiplier = 1.0, offset = 0.0;
  };
  std::optional<Mimic> mimic;
};

struct GripperDescription {
  std::string file;    ///< the file read
  std::string format;  ///< "urdf" or "sdf"
  std::string name;    ///< the robot's or model's
  std::string root;    ///< the link no joint moves
  std::vector<DescribedLink> links;
  std::vector<DescribedJoint> joints;
  std::vector<std::string> warnings;  ///< what was left out: visual meshes whose files are missing

  const DescribedLink* link(const std::string& name) const;
  const DescribedJoint* joint(const std::string& name) const;
  /// Every link's pose in the root link's frame (mm) with the joints at `q` (by name, mm or rad; a joint not given is
  /// at 0, a mimic joint follows its leader). Throws core::InputError for a value outside a joint's limits.
  std::map<std::string, Eigen::Isometry3d> link_poses(const std::map<std::string, double>& q) const;
};

/// Reads a .urdf, .xacro (expanded by expand_xacro) or .sdf file, its mesh URIs resolved through `packages` and its
/// folder. Checks it whole: links and joints name each other, one root, no loop, finite origins and limits, mesh
/// files present. Errors name the file and the element (core::InputError).
GripperDescription read_gripper_description(const std::string& path, const PackageMap& packages);

}  // namespace pinch::describe
