// SDF through sdformat (the plugin libpinch_sdformat.so): link poses resolved in the model frame, joints turned into
// parent -> joint -> child steps.
#include <sdf/Console.hh>
#include <sdf/sdf.hh>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "description_readers.h"
#include "pinch/core/error.h"

namespace pinch::describe {

namespace {

// a mesh file that is not there: an error for collision geometry, a warning for visual geometry
struct MissingMesh : core::InputError {
  using core::InputError::InputError;
};

constexpr double kMm = 1000.0;  // SDF is in metres

Eigen::Isometry3d to_mm(const ignition::math::Pose3d& p) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  const auto& q = p.Rot();
  T.linear() = Eigen::Quaterniond(q.W(), q.X(), q.Y(), q.Z()).normalized().toRotationMatrix();
  T.translation() = Eigen::Vector3d(p.Pos().X(), p.Pos().Y(), p.Pos().Z()) * kMm;
  return T;
}

std::string first_error(const sdf::Errors& errors) {
  return errors.empty() ? "" : errors.front().Message();
}

template <typename Element>
LinkGeometry geometry_of(const Element& e, const std::string& link, const PackageMap& packages, const std::string& file,
                         const std::string& where) {
  LinkGeometry out;
  out.name = e.Name();
  ignition::math::Pose3d pose;
  if (const auto errors = e.SemanticPose().Resolve(pose, link); !errors.empty())
    throw core::InputError(file, where, "its pose: " + first_error(errors));
  out.link_T_geometry = to_mm(pose);
  if (!out.link_T_geometry.matrix().allFinite()) throw core::InputError(file, where + " pose", "is not finite");
  const sdf::Geometry* g = e.Geom();
  if (!g) throw core::InputError(file, where, "has no geometry");
  if (const sdf::Mesh* m = g->MeshShape()) {
    out.kind = LinkGeometry::Kind::kMesh;
    out.mesh = resolve_uri(m->Uri(), packages, std::filesystem::path(file).parent_path().string(), file);
    out.scale = Eigen::Vector3d(m->Scale().X(), m->Scale().Y(), m->Scale().Z());
    if (!out.scale.allFinite() || out.scale.minCoeff() <= 0) throw core::InputError(file, where + " mesh scale", "must be positive numbers");
    if (!is_file(out.mesh)) throw MissingMesh(file, where + " mesh " + m->Uri(), "no such file: " + out.mesh);
  } else if (const sdf::Box* b = g->BoxShape()) {
    out.kind = LinkGeometry::Kind::kBox;
    out.size = Eigen::Vector3d(b->Size().X(), b->Size().Y(), b->Size().Z()) * kMm;
  } else if (const sdf::Cylinder* c = g->CylinderShape()) {
    out.kind = LinkGeometry::Kind::kCylinder;
    out.size = Eigen::Vector3d(c->Radius(), c->Length(), 0) * kMm;
  } else if (const sdf::Sphere* s = g->SphereShape()) {
    out.kind = LinkGeometry::Kind::kSphere;
    out.size = Eigen::Vector3d(s->Radius() * kMm, 0, 0);
  } else {
    throw core::InputError(file, where, "geometry of a kind Pinch does not read (mesh, box, cylinder, sphere)");
  }
  return out;
}

}  // namespace

namespace {
// the file loaded by sdformat, its includes found through the package map; its first error as ours, on one line
void load_root(sdf::Root& root, const std::string& path, const PackageMap& packages) {
  sdf::Console::Instance()->SetQuiet(true);  // its errors become ours, one line
  sdf::ParserConfig config;
  // mesh URIs are resolved by Pinch; sdformat only has to find included models
  config.SetFindCallback([&](const std::string& uri) {
    try {
      return resolve_uri(uri, packages, std::filesystem::path(path).parent_path().string(), path);
    } catch (const core::InputError&) {
      return std::string();
    }
  });
  sdf::Errors errors;
  try {
    errors = root.Load(path, config);
  } catch (const std::exception& e) {
    throw core::InputError(path, "sdf", e.what());
  }
  if (!errors.empty()) {
    std::string message = first_error(errors);
    std::replace(message.begin(), message.end(), '\n', ' ');
    throw core::InputError(path, "sdf", message);
  }
}

// a link with its collision and visual geometry (a visual mesh that is missing is a warning) and its pose in the model
DescribedLink link_of(const sdf::Link* link, const std::string& path, const PackageMap& packages,
                      std::map<std::string, Eigen::Isometry3d>& model_T_link, std::vector<std::string>& warnings) {
  DescribedLink l;
  l.name = link->Name();
  ignition::math::Pose3d pose;
  if (const auto errors = link->SemanticPose().Resolve(pose, "__model__"); !errors.empty())
    throw core::InputError(path, "link " + l.name + " pose", first_error(errors));
  model_T_link[l.name] = to_mm(pose);
  if (!model_T_link[l.name].matrix().allFinite()) throw core::InputError(path, "link " + l.name + " pose", "is not finite");
  for (uint64_t k = 0; k < link->CollisionCount(); ++k)
    l.collisions.push_back(geometry_of(*link->CollisionByIndex(k), l.name, packages, path, "link " + l.name + " collision"));
  for (uint64_t k = 0; k < link->VisualCount(); ++k) try {
      l.visuals.push_back(geometry_of(*link->VisualByIndex(k), l.name, packages, path, "link " + l.name + " visual"));
    } catch (const MissingMesh& e) {
      warnings.push_back(e.what());
    }
  return l;
}

// a joint's type, frames, axis and limits (mm for prismatic joints); the joint frame in the child's frame (SDF puts
// joints on their child), then in the parent's
void read_joint_frames(const sdf::Joint* joint, DescribedJoint& j, const std::string& path,
                       const std::map<std::string, Eigen::Isometry3d>& model_T_link) {
  switch (joint->Type()) {
    case sdf::JointType::FIXED: j.type = DescribedJoint::Type::kFixed; break;
    case sdf::JointType::PRISMATIC: j.type = DescribedJoint::Type::kPrismatic; break;
    case sdf::JointType::REVOLUTE:
    case sdf::JointType::CONTINUOUS: j.type = DescribedJoint::Type::kRevolute; break;
    default: j.type = DescribedJoint::Type::kOther;
  }
  ignition::math::Pose3d child_T_joint;
  if (const auto errors = joint->SemanticPose().Resolve(child_T_joint, j.child); !errors.empty())
    throw core::InputError(path, "joint " + j.name + " pose", first_error(errors));
  j.joint_T_child = to_mm(child_T_joint).inverse();
  j.parent_T_joint = model_T_link.at(j.parent).inverse() * model_T_link.at(j.child) * to_mm(child_T_joint);
  if (const sdf::JointAxis* axis = joint->Axis(0)) {
    ignition::math::Vector3d xyz;
    if (const auto errors = axis->ResolveXyz(xyz); !errors.empty())
      throw core::InputError(path, "joint " + j.name + " axis", first_error(errors));
    j.axis = Eigen::Vector3d(xyz.X(), xyz.Y(), xyz.Z());
    if (!(j.axis.norm() > 1e-9) || !j.axis.allFinite()) throw core::InputError(path, "joint " + j.name + " axis xyz", "must be a finite, non-zero vector");
    j.axis.normalize();
    const double unit = j.type == DescribedJoint::Type::kPrismatic ? kMm : 1.0;
    j.lower = axis->Lower() * unit, j.upper = axis->Upper() * unit;
    if (!std::isfinite(j.lower) || !std::isfinite(j.upper)) throw core::InputError(path, "joint " + j.name + " limit", "is not finite");
  }
}

// the root: the one link no joint has as its child
void find_root(GripperDescription& d, const std::map<std::string, int>& parents, const std::string& path) {
  for (const auto& l : d.links)
    if (!parents.count(l.name)) {
      if (!d.root.empty()) throw core::InputError(path, "link " + l.name, "and link " + d.root + " both have no parent: the links are not one tree");
      d.root = l.name;
    }
  if (d.root.empty()) throw core::InputError(path, "joint", "every link has a parent: the joints form a loop");
}
}  // namespace

GripperDescription read_sdf_file(const std::string& path, const PackageMap& packages) {
  sdf::Root root;
  load_root(root, path, packages);
  const sdf::Model* model = root.Model();
  if (!model) throw core::InputError(path, "model", "the file has no <model>");
  GripperDescription d;
  d.file = path;
  d.format = "sdf";
  d.name = model->Name();
  std::map<std::string, Eigen::Isometry3d> model_T_link;
  for (uint64_t i = 0; i < model->LinkCount(); ++i)
    d.links.push_back(link_of(model->LinkByIndex(i), path, packages, model_T_link, d.warnings));
  std::map<std::string, int> parents;
  for (uint64_t i = 0; i < model->JointCount(); ++i) {
    const sdf::Joint* joint = model->JointByIndex(i);
    DescribedJoint j;
    j.name = joint->Name();
    j.parent = joint->ParentLinkName();
    j.child = joint->ChildLinkName();
    if (!model_T_link.count(j.parent) || !model_T_link.count(j.child))
      throw core::InputError(path, "joint " + j.name, "joins a link that is not in the model (the world?)");
    if (++parents[j.child] > 1) throw core::InputError(path, "joint " + j.name, "gives the link '" + j.child + "' a second parent: a loop");
    read_joint_frames(joint, j, path, model_T_link);
    d.joints.push_back(std::move(j));
  }
  find_root(d, parents, path);
  return d;
}

}  // namespace pinch::describe

extern "C" __attribute__((visibility("default"))) void* pinch_plugin_read_sdf_file() {
  return reinterpret_cast<void*>(&pinch::describe::read_sdf_file);
}
