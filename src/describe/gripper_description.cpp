// Forward kinematics of a described hand, and which reader a file goes to.
#include "pinch/describe/gripper_description.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "description_readers.h"
#include "pinch/core/error.h"

namespace pinch::describe {

const DescribedLink* GripperDescription::link(const std::string& n) const {
  for (const auto& l : links)
    if (l.name == n) return &l;
  return nullptr;
}

const DescribedJoint* GripperDescription::joint(const std::string& n) const {
  for (const auto& j : joints)
    if (j.name == n) return &j;
  return nullptr;
}

std::map<std::string, Eigen::Isometry3d> GripperDescription::link_poses(const std::map<std::string, double>& q) const {
  auto value = [&](const DescribedJoint& j) {
    double v = 0.0;
    if (j.mimic) {
      const DescribedJoint* leader = joint(j.mimic->joint);
      if (!leader) throw core::InputError(file, "joint " + j.name + " mimic", "names the joint '" + j.mimic->joint + "', which is not defined");
      const auto it = q.find(leader->name);
      v = j.mimic->multiplier * (it == q.end() ? 0.0 : it->second) + j.mimic->offset;
    } else if (const auto it = q.find(j.name); it != q.end()) {
      v = it->second;
      const double slack = 1e-9 * std::max(1.0, std::abs(j.upper - j.lower));
      if (!(v >= j.lower - slack && v <= j.upper + slack))
        throw core::InputError(file, "joint " + j.name, "value " + std::to_string(v) + " is outside its limits [" +
                                                           std::to_string(j.lower) + ", " + std::to_string(j.upper) + "]");
    }
    return v;
  };
  std::map<std::string, Eigen::Isometry3d> pose{{root, Eigen::Isometry3d::Identity()}};
  // joints in any order: sweep until every reachable child is placed (a tree of n links needs at most n sweeps)
  for (std::size_t sweep = 0; sweep <= joints.size(); ++sweep) {
    bool placed = false;
    for (const DescribedJoint& j : joints) {
      if (pose.count(j.child) || !pose.count(j.parent)) continue;
      const double v = value(j);
      Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
      if (j.type == DescribedJoint::Type::kPrismatic) motion.translation() = j.axis * v;
      else if (j.type == DescribedJoint::Type::kRevolute) motion.linear() = Eigen::AngleAxisd(v, j.axis).toRotationMatrix();
      pose[j.child] = pose[j.parent] * j.parent_T_joint * motion * j.joint_T_child;
      placed = true;
    }
    if (!placed) break;
  }
  return pose;
}

GripperDescription read_gripper_description(const std::string& path, const PackageMap& packages) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (!is_file(path)) throw core::InputError(path, "", "no such file");
  if (ext == ".sdf") return read_sdf_file(path, packages);
  std::string xml;
  if (ext == ".xacro") {
    xml = expand_xacro(path, packages);
  } else if (ext == ".urdf") {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    xml = s.str();
  } else {
    throw core::InputError(path, "", "a gripper description is .urdf, .xacro or .sdf");
  }
  return read_urdf_text(xml, path, packages);
}

}  // namespace pinch::describe
