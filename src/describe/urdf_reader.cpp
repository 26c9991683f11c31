// URDF (and expanded xacro) through urdfdom, after our own check of the tree that names the element at fault.
#include <console_bridge/console.h>
#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>
#include <vector>

#include "description_readers.h"
#include "pinch/core/error.h"

namespace pinch::describe {

namespace {

// a mesh file that is not there: an error for collision geometry, a warning for visual geometry
struct MissingMesh : core::InputError {
  using core::InputError::InputError;
};

constexpr double kMm = 1000.0;  // URDF is in metres

Eigen::Isometry3d to_mm(const urdf::Pose& p) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).normalized().toRotationMatrix();
  T.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z) * kMm;
  return T;
}

// what urdfdom would refuse with a bare "failed", said with the element: names, one parent each, one root, numbers
void check_tree(const std::string& xml, const std::string& file) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.c_str()) != tinyxml2::XML_SUCCESS)
    throw core::InputError(file, "line " + std::to_string(doc.ErrorLineNum()), std::string("not XML: ") + doc.ErrorStr());
  const tinyxml2::XMLElement* robot = doc.FirstChildElement("robot");
  if (!robot) throw core::InputError(file, "robot", "no <robot> element: not a URDF");
  std::set<std::string> links;
  for (auto* l = robot->FirstChildElement("link"); l; l = l->NextSiblingElement("link")) {
    const char* n = l->Attribute("name");
    if (!n) throw core::InputError(file, "link (line " + std::to_string(l->GetLineNum()) + ")", "has no name");
    if (!links.insert(n).second) throw core::InputError(file, std::string("link ") + n, "is defined twice");
  }
  std::map<std::string, std::string> parent_of;
  for (auto* j = robot->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
    const std::string name = j->Attribute("name") ? j->Attribute("name") : "(line " + std::to_string(j->GetLineNum()) + ")";
    const auto* p = j->FirstChildElement("parent");
    const auto* c = j->FirstChildElement("child");
    const char* pl = p ? p->Attribute("link") : nullptr;
    const char* cl = c ? c->Attribute("link") : nullptr;
    if (!pl || !cl) throw core::InputError(file, "joint " + name, "needs <parent link=...> and <child link=...>");
    for (const char* l : {pl, cl})
      if (!links.count(l)) throw core::InputError(file, "joint " + name, std::string("names the link '") + l + "', which is not defined");
    if (!parent_of.emplace(cl, pl).second) throw core::InputError(file, "joint " + name, std::string("gives the link '") + cl + "' a second parent: a loop");
    for (const char* tag : {"origin", "axis", "limit", "mimic"})
      if (const auto* e = j->FirstChildElement(tag))
        for (const auto* a = e->FirstAttribute(); a; a = a->Next()) {
          if (std::string(a->Name()) == "joint") continue;
          std::istringstream s(a->Value());
          for (double v; s >> v;)
            if (!std::isfinite(v)) throw core::InputError(file, "joint " + name + " " + tag + " " + a->Name(), "is not a finite number");
          std::string word;
          s.clear();
          if (s >> word) throw core::InputError(file, "joint " + name + " " + tag + " " + a->Name(), "'" + std::string(a->Value()) + "' is not numbers");
        }
  }
  // following parents from every link must end at the root without coming back; each link is walked once (a
  // chain of n links would otherwise cost n^2 steps)
  std::map<std::string, int> state;  // 1: on the walk now, 2: known to reach the root
  for (const auto& l : links) {
    std::vector<std::string> walk;
    std::string at = l;
    while (state[at] == 0) {
      state[at] = 1;
      walk.push_back(at);
      const auto up = parent_of.find(at);
      if (up == parent_of.end()) break;
      at = up->second;
      if (state[at] == 1) throw core::InputError(file, "link " + l, "its joints form a loop");
    }
    for (const auto& w : walk) state[w] = 2;
  }
  std::size_t roots = 0;
  for (const auto& l : links) roots += !parent_of.count(l);
  if (links.empty()) throw core::InputError(file, "link", "the description has no links");
  if (roots != 1) throw core::InputError(file, "joint", std::to_string(roots) + " links have no parent: the links are not one tree");
}

LinkGeometry geometry_of(const urdf::GeometrySharedPtr& g, const urdf::Pose& origin, const PackageMap& packages,
                         const std::string& file, const std::string& where) {
  LinkGeometry out;
  out.link_T_geometry = to_mm(origin);
  if (!g) throw core::InputError(file, where, "has no geometry");
  switch (g->type) {
    case urdf::Geometry::MESH: {
      const auto& m = static_cast<const urdf::Mesh&>(*g);
      out.kind = LinkGeometry::Kind::kMesh;
      out.mesh = resolve_uri(m.filename, packages, std::filesystem::path(file).parent_path().string(), file);
      out.scale = Eigen::Vector3d(m.scale.x, m.scale.y, m.scale.z);
      if (!out.scale.allFinite() || out.scale.minCoeff() <= 0) throw core::InputError(file, where + " mesh scale", "must be positive numbers");
      if (!is_file(out.mesh)) throw MissingMesh(file, where + " mesh " + m.filename, "no such file: " + out.mesh);
      break;
    }
    case urdf::Geometry::BOX: {
      const auto& b = static_cast<const urdf::Box&>(*g);
      out.kind = LinkGeometry::Kind::kBox;
      out.size = Eigen::Vector3d(b.dim.x, b.dim.y, b.dim.z) * kMm;
      break;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& c = static_cast<const urdf::Cylinder&>(*g);
      out.kind = LinkGeometry::Kind::kCylinder;
      out.size = Eigen::Vector3d(c.radius, c.length, 0) * kMm;
      break;
    }
    case urdf::Geometry::SPHERE:
      out.kind = LinkGeometry::Kind::kSphere;
      out.size = Eigen::Vector3d(static_cast<const urdf::Sphere&>(*g).radius * kMm, 0, 0);
      break;
  }
  return out;
}

}  // namespace

GripperDescription read_urdf_text(const std::string& xml, const std::string& file, const PackageMap& packages) {
  check_link_count(xml, file);
  check_tree(xml, file);
  console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_NONE);  // its errors become ours, one line
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(xml);
  } catch (const std::exception& e) {  // urdfdom throws for numbers it cannot read
    throw core::InputError(file, "robot", std::string("urdfdom: ") + e.what());
  }
  if (!model) throw core::InputError(file, "robot", "urdfdom could not read it (a joint without its limits, or an unknown joint type?)");
  GripperDescription d;
  d.file = file;
  d.format = "urdf";
  d.name = model->getName();
  d.root = model->getRoot() ? model->getRoot()->name : "";
  for (const auto& [name, link] : model->links_) {
    DescribedLink l;
    l.name = name;
    for (const auto& c : link->collision_array) {
      l.collisions.push_back(geometry_of(c->geometry, c->origin, packages, file, "link " + name + " collision"));
      l.collisions.back().name = c->name;
    }
    for (const auto& v : link->visual_array) try {
        l.visuals.push_back(geometry_of(v->geometry, v->origin, packages, file, "link " + name + " visual"));
      } catch (const MissingMesh& e) {
        d.warnings.push_back(e.what());
      }
    d.links.push_back(std::move(l));
  }
  for (const auto& [name, joint] : model->joints_) {
    DescribedJoint j;
    j.name = name;
    j.parent = joint->parent_link_name;
    j.child = joint->child_link_name;
    j.type = joint->type == urdf::Joint::FIXED       ? DescribedJoint::Type::kFixed
             : joint->type == urdf::Joint::PRISMATIC ? DescribedJoint::Type::kPrismatic
             : joint->type == urdf::Joint::REVOLUTE || joint->type == urdf::Joint::CONTINUOUS ? DescribedJoint::Type::kRevolute
                                                                                             : DescribedJoint::Type::kOther;
    j.parent_T_joint = to_mm(joint->parent_to_joint_origin_transform);
    const Eigen::Vector3d axis(joint->axis.x, joint->axis.y, joint->axis.z);
    if (j.type == DescribedJoint::Type::kPrismatic || j.type == DescribedJoint::Type::kRevolute) {
      if (!(axis.norm() > 1e-9)) throw core::InputError(file, "joint " + name + " axis", "is zero");
      j.axis = axis.normalized();
    }
    if (joint->limits) {
      const double unit = j.type == DescribedJoint::Type::kPrismatic ? kMm : 1.0;
      j.lower = joint->limits->lower * unit, j.upper = joint->limits->upper * unit;
    }
    if (joint->mimic) j.mimic = DescribedJoint::Mimic{joint->mimic->joint_name, joint->mimic->multiplier,
                                                       joint->mimic->offset * (j.type == DescribedJoint::Type::kPrismatic ? kMm : 1.0)};
    d.joints.push_back(std::move(j));
  }
  return d;
}

}  // namespace pinch::describe
