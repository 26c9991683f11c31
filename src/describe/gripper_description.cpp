// Forward kinematics of a described hand, and which reader a file goes to.
#include "pinch/describe/gripper_description.h"

#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <vector>
#include <sstream>

#include "description_readers.h"
#include "pinch/core/backend.h"
#include "pinch/core/error.h"

namespace pinch::describe {

void check_link_count(const std::string& xml, const std::string& file) {
  std::size_t links = 0;
  for (std::size_t at = xml.find("<link"); at != std::string::npos; at = xml.find("<link", at + 5))
    if (at + 5 < xml.size() && (std::isspace(static_cast<unsigned char>(xml[at + 5])) || xml[at + 5] == '>' || xml[at + 5] == '/'))
      if (++links > kMaxDescriptionLinks)
        throw core::InputError(file, "link", "more than " + std::to_string(kMaxDescriptionLinks) +
                                                 " links: not a hand (a hand description has tens)");
}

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
  std::map<std::string, const DescribedJoint*> by_name;
  std::multimap<std::string, const DescribedJoint*> below;  // a parent link's joints, in the description's order
  for (const DescribedJoint& j : joints) by_name.emplace(j.name, &j), below.emplace(j.parent, &j);
  auto value = [&](const DescribedJoint& j) {
    double v = 0.0;
    if (j.mimic) {
      const auto leader = by_name.find(j.mimic->joint);
      if (leader == by_name.end())
        throw core::InputError(file, "joint " + j.name + " mimic", "names the joint '" + j.mimic->joint + "', which is not defined");
      const auto it = q.find(leader->second->name);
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
  // down the tree from the root, each joint once: linear in the links whatever the joints' order
  std::vector<std::string> open{root};
  while (!open.empty()) {
    const std::string parent = open.back();
    open.pop_back();
    for (auto [it, end] = below.equal_range(parent); it != end; ++it) {
      const DescribedJoint& j = *it->second;
      if (pose.count(j.child)) continue;
      Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
      const double v = value(j);
      if (j.type == DescribedJoint::Type::kPrismatic) motion.translation() = j.axis * v;
      else if (j.type == DescribedJoint::Type::kRevolute) motion.linear() = Eigen::AngleAxisd(v, j.axis).toRotationMatrix();
      pose[j.child] = pose[parent] * j.parent_T_joint * motion * j.joint_T_child;
      open.push_back(j.child);
    }
  }
  return pose;
}

GripperDescription read_gripper_description(const std::string& path, const PackageMap& packages) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (!is_file(path)) throw core::InputError(path, "", "no such file");
  if (ext == ".sdf") {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    check_link_count(s.str(), path);
    // sdformat is a plugin: linked into every program, its static initialisers would compile regular expressions in
    // every process, hands or none
    static const auto read_sdf = core::plugin_function<decltype(&read_sdf_file)>("sdformat", "pinch_plugin_read_sdf_file");
    return read_sdf(path, packages);
  }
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
