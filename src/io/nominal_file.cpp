// Reader and writer of nominal-grasp JSON files.
#include "pinch/io/nominal_file.h"

#include "pinch/io/json_fields.h"
#include "pinch/core/atomic_file.h"

namespace pinch::io {

Eigen::Isometry3d NominalGraspEntry::pose() const {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear().col(0) = pinch;
  T.linear().col(1) = approach.cross(pinch);
  T.linear().col(2) = approach;
  T.translation() = point;
  return T;
}

namespace {
std::vector<NominalGraspEntry> nominal_grasps(const nlohmann::json& list, const std::string& file, const std::string& field,
                                              bool allow_empty) {
  if (!list.is_array() || list.size() < (allow_empty ? 0u : 1u) || list.size() > 10000)
    throw core::InputError(file, field, allow_empty ? "expected up to 10000 grasps" : "expected 1 to 10000 grasps");
  std::vector<NominalGraspEntry> out;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string prefix = field + "[" + std::to_string(i) + "]";
    JsonFields g(list[i], file, prefix);
    NominalGraspEntry e;
    e.name = g.string_or("name", prefix);
    e.point = vec3(g.raw("point"), file, g.name("point"));
    e.approach = vec3(g.raw("approach"), file, g.name("approach"));
    e.pinch = vec3(g.raw("pinch"), file, g.name("pinch"));
    g.finish();
    if (e.approach.norm() < 1e-9) g.fail("approach", "zero vector");
    if (e.pinch.norm() < 1e-9) g.fail("pinch", "zero vector");
    e.approach.normalize();
    e.pinch.normalize();
    if (std::abs(e.approach.dot(e.pinch)) > 1e-3) g.fail("pinch", "not perpendicular to approach");
    e.pinch = (e.pinch - e.pinch.dot(e.approach) * e.approach).normalized();
    out.push_back(e);
  }
  return out;
}

}  // namespace

std::vector<NominalGraspEntry> parse_nominal_grasps(const std::string& array_text, const std::string& file, const std::string& field,
                                                     bool allow_empty) {
  return nominal_grasps(parse_json(array_text, file), file, field, allow_empty);
}

std::vector<NominalGraspEntry> read_nominal_grasps(const std::string& path) {
  const nlohmann::json j = parse_json(core::read_file(path), path);
  JsonFields f(j, path);
  f.expect_part_frame_header("pinch-nominal-grasps");
  f.string_or("part", "");
  f.string_or("conventions", "");
  std::vector<NominalGraspEntry> out = nominal_grasps(f.raw("grasps"), path, "grasps", false);
  f.finish();
  return out;
}

void write_nominal_grasps(const std::string& path, const std::vector<NominalGraspEntry>& grasps, const std::string& part_file) {
  nlohmann::json j{{"format", "pinch-nominal-grasps"}, {"version", 1}, {"units", "mm"}, {"frame", "part"},
                   {"part", part_file},
                   {"conventions", "point = gripper frame origin (grasp point); approach = a (gripper z, palm to "
                                   "fingertips); pinch = p (gripper x, finger 1 to finger 2)"}};
  j["grasps"] = nlohmann::json::array();
  for (const auto& g : grasps)
    j["grasps"].push_back({{"name", g.name},
                           {"point", {g.point.x(), g.point.y(), g.point.z()}},
                           {"approach", {g.approach.x(), g.approach.y(), g.approach.z()}},
                           {"pinch", {g.pinch.x(), g.pinch.y(), g.pinch.z()}}});
  core::write_file_atomically(path, j.dump(2) + "\n");
}

}  // namespace pinch::io
