// Reads the Pinch gripper file, box (version 1) or described (version 2), and records the second whole.
#include "pinch/describe/gripper_file.h"

#include <array>
#include <filesystem>

#include "pinch/core/error.h"
#include "pinch/core/gripper_dimensions.h"
#include "pinch/core/atomic_file.h"
#include "pinch/io/json_fields.h"
#include "pinch/io/json_files.h"
#include "pinch/io/sha256.h"

namespace pinch::describe {

using nlohmann::json;

namespace {

std::string absolute(const std::string& path, const std::string& base_dir) {
  std::filesystem::path p(path);
  if (p.is_relative()) p = std::filesystem::path(base_dir) / p;
  std::error_code ec;  // a path the system cannot resolve stays as written, and is then refused as not found
  const std::filesystem::path a = std::filesystem::absolute(p, ec);
  if (ec) return p.lexically_normal().string();
  const std::filesystem::path c = std::filesystem::weakly_canonical(a, ec);
  return (ec ? a.lexically_normal() : c).string();
}

std::vector<std::string> names(io::JsonFields& f, const std::string& key) {
  const json& v = f.raw(key);
  std::vector<std::string> out;
  if (v.is_string()) return {v.get<std::string>()};
  if (!v.is_array()) f.fail(key, "expected a link name or an array of them");
  for (const auto& x : v) {
    if (!x.is_string()) f.fail(key, "expected link names");
    out.push_back(x.get<std::string>());
  }
  return out;
}

Eigen::Vector3d finite3(const json& v, const std::string& file, const std::string& field) {
  return io::vec3(v, file, field);
}

json pose_json(const Eigen::Isometry3d& T) {
  const Eigen::Quaterniond q(T.linear());
  return {{"xyz_mm", {T.translation().x(), T.translation().y(), T.translation().z()}}, {"quaternion_wxyz", {q.w(), q.x(), q.y(), q.z()}}};
}

// the choices of a version-2 file, its paths made absolute against `base_dir`
// One of two named choices, the first when the key is absent; refused with both names otherwise.
template <class Choice>
Choice choice(io::JsonFields& f, const std::string& key, Choice first, Choice second) {
  const std::array<Choice, 2> options{first, second};
  const std::string given = f.string_or(key, std::string(name(options[0])));
  for (Choice o : options)
    if (given == name(o)) return o;
  f.fail(key, "expected \"" + std::string(name(options[0])) + "\" or \"" + std::string(name(options[1])) + "\"");
  return options[0];
}

GripperChoices choices_of(const json& j, const std::string& file, const std::string& base_dir) {
  io::JsonFields f(j, file);
  f.expect("format", "pinch-gripper");
  f.integer("version", 2, 2);
  if (f.string_or("units", "mm") != "mm") f.fail("units", "only \"mm\" is supported");
  GripperChoices c;
  c.name = f.string_or("name", "described");
  c.description = absolute(f.string("description"), base_dir);
  if (f.has("packages")) {
    const json& p = f.raw("packages");
    if (!p.is_object()) f.fail("packages", "expected {\"package\": \"folder\", ...}");
    for (auto it = p.begin(); it != p.end(); ++it) {
      if (!it.value().is_string()) f.fail("packages." + it.key(), "expected a folder");
      c.packages[it.key()] = absolute(it.value().get<std::string>(), base_dir);
    }
  }
  c.geometry = choice(f, "geometry", SolidSource::kCollision, SolidSource::kVisual);
  const json& fingers = f.raw("fingers");
  if (!fingers.is_array() || fingers.size() != 2) f.fail("fingers", "expected [finger 1, finger 2], each a link or an array of links");
  for (int k = 0; k < 2; ++k) {
    json wrap{{"links", fingers[k]}};
    io::JsonFields w(wrap, file, "fingers[" + std::to_string(k) + "]");
    c.fingers[k] = names(w, "links");
  }
  if (f.has("palm")) c.palm = names(f, "palm");
  const json& joints = f.raw("joints");
  if (!joints.is_object() || joints.empty()) f.fail("joints", "expected {\"joint\": {\"open\": v, \"closed\": v}, ...} (mm or rad)");
  for (auto it = joints.begin(); it != joints.end(); ++it) {
    io::JsonFields jf(it.value(), file, "joints." + it.key());
    GripperChoices::Actuated a{it.key(), {}, {}};
    if (jf.has("open")) a.open = jf.number("open", -1e6, 1e6);
    if (jf.has("closed")) a.closed = jf.number("closed", -1e6, 1e6);
    jf.finish();
    c.joints.push_back(a);
  }
  c.closing = choice(f, "closing", Closing::kPrismatic, Closing::kLinkage);
  if (f.has("opening_mm")) c.opening = f.number("opening_mm", 0.0, 1e4);
  if (f.has("pads")) {
    const json& pads = f.raw("pads");
    if (!pads.is_array() || pads.size() != 2) f.fail("pads", "expected [pad of finger 1, pad of finger 2], each {\"link\", \"element\"} or null");
    for (int k = 0; k < 2; ++k) {
      if (pads[k].is_null()) continue;
      io::JsonFields pf(pads[k], file, "pads[" + std::to_string(k) + "]");
      c.pads[k] = GripperChoices::Pad{pf.string("link"), pf.string_or("element", "")};
      pf.finish();
    }
  }
  if (f.has("approach")) {
    const Eigen::Vector3d a = finite3(f.raw("approach"), file, "approach");
    if (!(a.norm() > 1e-9)) f.fail("approach", "is zero");
    c.approach = a.normalized();
  }
  if (f.has("tcp")) {
    io::JsonFields tf(f.raw("tcp"), file, "tcp");
    GripperChoices::Tcp t;
    t.link = tf.string("link");
    if (tf.has("xyz_mm")) t.xyz = finite3(tf.raw("xyz_mm"), file, "tcp.xyz_mm");
    if (tf.has("rpy")) t.rpy = finite3(tf.raw("rpy"), file, "tcp.rpy");
    tf.finish();
    c.tcp = t;
  }
  c.grasp_point = choice(f, "grasp_point", GraspPoint::kPads, GraspPoint::kTcp);
  f.has("derived");  // what an earlier read found: recomputed, its description hash checked by the caller
  f.finish();
  return c;
}

// Version 1: the box gripper, its dimensions in mm (core::kGripperDimensions holds their limits).
core::GripperSpec parse_box_gripper(const json& j, const std::string& file) {
  io::JsonFields f(j, file);
  f.expect_header("pinch-gripper");
  if (f.string_or("units", "mm") != "mm") f.fail("units", "only \"mm\" is supported");
  core::GripperSpec g;
  g.name = f.string_or("name", g.name);
  for (const core::GripperDimension& d : core::kGripperDimensions) g.*d.field = f.number(d.key, d.lo, d.hi);
  f.finish();
  if (g.pad_length > g.finger_length) f.fail("pad_length", "longer than finger_length");
  if (g.insertion_depth > g.finger_length) f.fail("insertion_depth", "deeper than finger_length");
  if (g.palm_width < g.max_opening + 2.0 * g.finger_thickness)
    f.fail("palm_width", "narrower than max_opening + 2 * finger_thickness: the fingers would hang off the palm");
  return g;
}

}  // namespace

core::GripperSpec parse_gripper_file(const std::string& text, const std::string& file, const std::string& base_dir,
                                     GripperModelFacts* facts_out) {
  const json j = io::parse_json(text, file);
  // both versions are read here, so the one refusal of a version names both
  if (j.is_object() && j.contains("version") && j.at("version") != 1 && j.at("version") != 2)
    throw core::InputError(file, "version", j.at("version").dump().substr(0, 40) + " is not a gripper file version this Pinch reads (1: the box "
                                            "gripper, 2: a maker's description)");
  if (!j.is_object() || !j.contains("version") || j.at("version") != 2) return parse_box_gripper(j, file);
  const GripperChoices c = choices_of(j, file, base_dir);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(c.description, ec)) throw core::InputError(file, "description", "no such file: " + c.description);
  const std::string sha = io::sha256_file(c.description);
  if (j.contains("derived") && j.at("derived").is_object() && j.at("derived").contains("description_sha256") &&
      j.at("derived").at("description_sha256") != sha)
    throw core::InputError(file, "derived.description_sha256", c.description + " has changed since this gripper was recorded");
  GripperModelFacts facts;
  core::GripperSpec g;
  GripperDescription d;
  try {
    d = read_gripper_description(c.description, c.packages);
    g = build_gripper(d, c, file, &facts);
  } catch (const core::InputError& e) {
    if (e.file() == file) throw;
    throw core::InputError(file, "description", e.what());  // both files named: the gripper file and what it read
  }

  json out = j;
  out["description"] = c.description;
  json packages = json::object();
  for (const auto& [k, v] : c.packages) packages[k] = v;
  out["packages"] = packages;
  json path = json::array();
  for (const auto& p : g.meshes->pad_path) path.push_back({p[0], p[1]});
  json open = json::object(), closed = json::object();
  for (const auto& [k, v] : facts.open) open[k] = v;
  for (const auto& [k, v] : facts.closed) closed[k] = v;
  out["derived"] = {
      {"frame", "G: x pinching (finger 1 to finger 2), z approach, origin the centre of Psi_g; quaternions w, x, y, z"},
      {"description_sha256", sha},
      {"max_opening", g.max_opening},
      {"min_opening", facts.min_opening},
      {"grasp_region_z", {g.insertion_depth - g.pad_length, g.insertion_depth}},
      {"pad_path_gap_shift", path},
      {"open", open},
      {"closed", closed},
      {"root_link", d.root},
      {"root_T_gripper", pose_json(facts.root_T_gripper)},
      {"gripper_T_tcp", facts.gripper_T_tcp ? pose_json(*facts.gripper_T_tcp) : json(nullptr)},
      {"triangles", {g.meshes->solids[0].triangles.size(), g.meshes->solids[1].triangles.size(), g.meshes->solids[2].triangles.size()}}};
  auto meshes = std::make_shared<core::GripperMeshes>(*g.meshes);
  meshes->file_json = out.dump(2) + "\n";
  g.meshes = meshes;
  if (facts_out) *facts_out = facts;
  return g;
}

core::GripperSpec read_gripper_file(const std::string& path, GripperModelFacts* facts) {
  return parse_gripper_file(core::read_file(path), path, std::filesystem::path(path).parent_path().string(), facts);
}

}  // namespace pinch::describe
