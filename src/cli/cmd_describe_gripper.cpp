// pinch describe-gripper: reads a hand's URDF, xacro or SDF as Pinch reads it, and prints its links and joints.
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "pinch/core/error.h"
#include "pinch/describe/gripper_description.h"
#include "verbs.h"

namespace pinch::cli {

void add_describe_gripper(CLI::App& app) {
  struct Opts {
    std::string path;
    std::vector<std::string> packages;
    bool json = false;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* sub = app.add_subcommand("describe-gripper", "Read a hand's URDF, xacro or SDF (#16): its links, geometry and joints in mm");
  sub->add_option("description", o->path, "the .urdf, .xacro or .sdf file")->required();
  sub->add_option("--package", o->packages, "PKG=DIR: where package://PKG/ and $(find PKG) point (repeatable; PKG may be PKG/FOLDER)");
  sub->add_flag("--json", o->json, "machine-readable output");
  sub->callback([o] {
    describe::PackageMap packages;
    for (const std::string& p : o->packages) {
      const std::size_t eq = p.find('=');
      if (eq == std::string::npos || eq == 0 || eq + 1 == p.size()) throw core::InputError("", "--package", "'" + p + "' is not PKG=DIR");
      packages[p.substr(0, eq)] = p.substr(eq + 1);
    }
    const describe::GripperDescription d = describe::read_gripper_description(o->path, packages);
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
    if (o->json) {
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
  });
}

}  // namespace pinch::cli
