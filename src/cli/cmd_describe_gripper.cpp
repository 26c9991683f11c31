// pinch describe-gripper: reads a hand's URDF, xacro or SDF as Pinch reads it, and prints its links and joints.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "pinch/core/error.h"
#include "pinch/describe/gripper_description.h"
#include "pinch/describe/box_gripper_urdf.h"
#include "pinch/describe/gripper_file.h"
#include "pinch/core/atomic_file.h"
#include "pinch/io/json_files.h"
#include "verbs.h"

namespace pinch::cli {

namespace {
struct Opts {
  std::string path;
  std::vector<std::string> packages;
  bool json = false;
  std::string box_urdf;
};

// a Pinch gripper file: the model Pinch makes of it, or with --write-urdf a box gripper's URDF
void describe_gripper_file(const Opts& o) {
  describe::GripperModelFacts facts;
  const core::GripperSpec g = describe::read_gripper_file(o.path, &facts);
  if (!o.box_urdf.empty()) {
    if (g.meshes) throw core::InputError(o.path, "version", "--write-urdf writes the box gripper (version 1) as URDF");
    std::filesystem::create_directories(o.box_urdf);
    core::write_file_atomically(o.box_urdf + "/box_gripper.urdf", describe::box_gripper_urdf(g));
    core::write_file_atomically(o.box_urdf + "/box_gripper.json", describe::box_gripper_file(g, "box_gripper.urdf"));
    std::printf("wrote       %s/box_gripper.urdf and box_gripper.json\n", o.box_urdf.c_str());
    return;
  }
  if (o.json) {
    std::cout << io::gripper_to_json(g);
    return;
  }
  std::printf("gripper     %s (%s)\n", g.name.c_str(), g.meshes ? "described" : "box");
  std::printf("opening     %.1f mm fully open, %.1f mm closed\n", g.max_opening, g.meshes ? facts.min_opening : 0.0);
  std::printf("Psi_g       z %.1f to %.1f mm in G (pads %.1f and %.1f mm along the approach)\n", g.insertion_depth - g.pad_length,
              g.insertion_depth, facts.pad_height[0], facts.pad_height[1]);
  if (g.meshes) {
    const auto& t = facts.root_T_gripper.translation();
    std::printf("G           at (%.1f, %.1f, %.1f) mm in the root link's frame\n", t.x(), t.y(), t.z());
    if (facts.gripper_T_tcp) {
      const auto& c = facts.gripper_T_tcp->translation();
      std::printf("TCP         at (%.1f, %.1f, %.1f) mm in G\n", c.x(), c.y(), c.z());
    }
    if (!g.meshes->pad_path.empty())
      std::printf("pad path    Psi_g moves %.1f mm along the approach as the pads close to %.1f mm\n", g.meshes->pad_path.back()[1],
                  g.meshes->pad_path.back()[0]);
    for (int k = 0; k < 3; ++k)
      std::printf("%-11s %zu triangles\n", k == 2 ? "palm" : k == 0 ? "finger 1" : "finger 2", g.meshes->solids[k].triangles.size());
  }
}

describe::PackageMap package_map(const std::vector<std::string>& flags) {
  describe::PackageMap packages;
  for (const std::string& p : flags) {
    const std::size_t eq = p.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == p.size()) throw core::InputError("", "--package", "'" + p + "' is not PKG=DIR");
    packages[p.substr(0, eq)] = p.substr(eq + 1);
  }
  return packages;
}

// a URDF, xacro or SDF: its links and joints as Pinch reads them
void describe_description(const Opts& o) {
  const describe::GripperDescription d = describe::read_gripper_description(o.path, package_map(o.packages));
  static const char* types[] = {"fixed", "prismatic", "revolute", "other"};
  static const char* kinds[] = {"mesh", "box", "cylinder", "sphere"};
  nlohmann::json links = nlohmann::json::array(), joints = nlohmann::json::array();
  for (const auto& l : d.links) {
    nlohmann::json c = nlohmann::json::array();
    for (const auto& g : l.collisions) c.push_back({{"kind", kinds[static_cast<int>(g.kind)]}, {"mesh", g.mesh}});
    links.push_back({{"name", l.name}, {"collisions", c}, {"visuals", l.visuals.size()}});
  }
  for (const auto& j : d.joints) {
    nlohmann::json row{{"name", j.name}, {"type", types[static_cast<int>(j.type)]}, {"parent", j.parent}, {"child", j.child},
                       {"lower", j.lower}, {"upper", j.upper}, {"axis", {j.axis.x(), j.axis.y(), j.axis.z()}}};
    if (j.mimic) row["mimic"] = {{"joint", j.mimic->joint}, {"multiplier", j.mimic->multiplier}};
    joints.push_back(row);
  }
  if (o.json) {
    std::cout << nlohmann::json{{"file", d.file}, {"format", d.format}, {"name", d.name}, {"root", d.root}, {"units", "mm, rad"},
                                {"links", links}, {"joints", joints}, {"warnings", d.warnings}}.dump(2) << "\n";
    return;
  }
  std::printf("description %s (%s, %s): root link %s, %zu links, %zu joints\n", d.file.c_str(), d.format.c_str(), d.name.c_str(),
              d.root.c_str(), d.links.size(), d.joints.size());
  for (const auto& j : d.joints) {
    std::printf("joint       %-28s %-9s %s -> %s", j.name.c_str(), types[static_cast<int>(j.type)], j.parent.c_str(), j.child.c_str());
    if (j.type == describe::DescribedJoint::Type::kPrismatic) std::printf(", %g to %g mm", j.lower, j.upper);
    if (j.type == describe::DescribedJoint::Type::kRevolute) std::printf(", %g to %g rad", j.lower, j.upper);
    if (j.mimic) std::printf(", mimics %s x %g", j.mimic->joint.c_str(), j.mimic->multiplier);
    std::printf("\n");
  }
  for (const auto& w : d.warnings) std::printf("warning     %s\n", w.c_str());
}

void run_describe_gripper(const Opts& o) {
  if (o.path.size() > 5 && o.path.compare(o.path.size() - 5, 5, ".json") == 0)
    describe_gripper_file(o);
  else
    describe_description(o);
}
}  // namespace

void add_describe_gripper(CLI::App& app) {
  auto o = std::make_shared<Opts>();
  CLI::App* sub = app.add_subcommand("describe-gripper", "Read a hand's URDF, xacro or SDF: its links, geometry and joints in mm");
  sub->add_option("description", o->path, "the .urdf, .xacro or .sdf file, or a Pinch gripper .json (prints the model Pinch makes of it)")->required();
  sub->add_option("--package", o->packages, "PKG=DIR: where package://PKG/ and $(find PKG) point (repeatable; PKG may be PKG/FOLDER)");
  sub->add_flag("--json", o->json, "machine-readable output");
  sub->add_option("--write-urdf", o->box_urdf, "DIR: write a box gripper's .json as DIR/box_gripper.urdf and the Pinch gripper file DIR/box_gripper.json that reads it");
  sub->callback([o] { run_describe_gripper(*o); });
}

}  // namespace pinch::cli
