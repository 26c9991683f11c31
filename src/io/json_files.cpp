// Readers and writers of skeleton, gripper and parameter JSON, strict about every field.
#include "pinch/io/json_files.h"

#include "pinch/core/grasp_set.h"

#include <cmath>

#include "pinch/core/gripper_dimensions.h"
#include "pinch/core/param_table.h"
#include "pinch/io/json_fields.h"
#include "pinch/core/atomic_file.h"

namespace pinch::io {

using nlohmann::json;

core::Skeleton parse_skeleton(const std::string& text, const std::string& file) {
  const json j = parse_json(text, file);
  JsonFields f(j, file);
  f.expect_part_frame_header("pinch-skeleton");
  core::Skeleton s;
  if (f.has("part")) {
    JsonFields p(f.raw("part"), file, "part");
    s.part_file = p.string_or("file", "");
    s.part_sha256 = p.string_or("sha256", "");
    p.finish();
  }
  const json& nodes = f.raw("nodes");
  if (!nodes.is_array()) f.fail("nodes", "expected an array of [x, y, z]");
  if (nodes.size() > 100000) f.fail("nodes", "more than 100000 nodes");
  for (std::size_t i = 0; i < nodes.size(); ++i) s.nodes.push_back(vec3(nodes[i], file, "nodes[" + std::to_string(i) + "]"));
  const json& segs = f.raw("segments");
  if (!segs.is_array() || segs.empty()) f.fail("segments", "expected a non-empty array of [a, b] node pairs");
  if (segs.size() > 100000) f.fail("segments", "more than 100000 segments");
  for (std::size_t i = 0; i < segs.size(); ++i) {
    const std::string field = "segments[" + std::to_string(i) + "]";
    const json& e = segs[i];
    if (!e.is_array() || e.size() != 2 || !e[0].is_number_integer() || !e[1].is_number_integer())
      throw core::InputError(file, field, "expected [a, b] with integer node indices");
    const long a = e[0].get<long>(), b = e[1].get<long>();
    const long n = static_cast<long>(s.nodes.size());
    if (a < 0 || a >= n || b < 0 || b >= n) throw core::InputError(file, field, "node index out of range 0.." + std::to_string(n - 1));
    if ((s.nodes[a] - s.nodes[b]).norm() < 1e-6) throw core::InputError(file, field, "zero-length segment");
    for (std::size_t k = 0; k < s.segments.size(); ++k) {
      const auto& o = s.segments[k];
      if ((o[0] == a && o[1] == b) || (o[0] == b && o[1] == a))
        throw core::InputError(file, field, "duplicate of segments[" + std::to_string(k) + "]");
    }
    s.segments.push_back({static_cast<int>(a), static_cast<int>(b)});
  }
  f.finish();
  return s;
}

std::string skeleton_to_json(const core::Skeleton& s) {
  json j;
  j["format"] = "pinch-skeleton";
  j["version"] = 1;
  j["units"] = "mm";
  j["frame"] = "part";
  j["part"] = {{"file", s.part_file}, {"sha256", s.part_sha256}};
  j["nodes"] = json::array();
  for (const auto& n : s.nodes) j["nodes"].push_back({n.x(), n.y(), n.z()});
  j["segments"] = json::array();
  for (const auto& e : s.segments) j["segments"].push_back({e[0], e[1]});
  return j.dump(2) + "\n";
}

void record_inputs(core::GraspSet& set, const char* part_units, const core::Skeleton& skeleton, const core::GripperSpec& gripper,
                   const core::Params& params) {
  core::Params used = params;
  used.average_radius = set.grid.average_radius;
  used.delta_theta = set.grid.delta_theta;
  used.delta_phi = set.grid.delta_phi;
  used.pad_radius = set.pad_radius;
  set.part_units = part_units;
  set.skeleton_json = skeleton_to_json(skeleton);
  set.gripper_json = gripper_to_json(gripper);
  set.params_json = params_to_json(used);
}

std::string gripper_to_json(const core::GripperSpec& g) {
  if (g.meshes) return g.meshes->file_json;  // a described gripper: its Pinch gripper file, recorded whole
  json j{{"format", "pinch-gripper"}, {"version", 1}, {"units", "mm"}, {"name", g.name},
         {"max_opening", g.max_opening}, {"finger_length", g.finger_length}, {"finger_width", g.finger_width},
         {"finger_thickness", g.finger_thickness}, {"pad_length", g.pad_length},
         {"insertion_depth", g.insertion_depth}, {"palm_width", g.palm_width}, {"palm_depth", g.palm_depth},
         {"palm_height", g.palm_height}};
  return j.dump(2) + "\n";
}

core::Params parse_params(const std::string& text, const std::string& file) {
  const json j = parse_json(text, file);
  JsonFields f(j, file);
  f.expect_header("pinch-params");
  core::Params p;
  for (const core::RealParam& r : core::kRealParams) p.*r.field = f.number_or(r.key, p.*r.field, r.lo, r.hi);
  if (f.has(core::kRho.key)) {
    const json& r = f.raw(core::kRho.key);
    if (!r.is_array() || r.size() != 3) f.fail(core::kRho.key, "expected [n_d, n_theta, n_phi]");
    for (int k = 0; k < 3; ++k) {
      if (!r[k].is_number_integer()) f.fail(core::kRho.key, "each size " + *core::why_not(core::kRho, 0));
      if (const auto why = core::why_not(core::kRho, r[k].get<long>())) f.fail(core::kRho.key, "each size " + *why);
      p.rho[k] = r[k].get<int>();
    }
  }
  if (f.has(core::kDraws.key)) p.draws = static_cast<int>(f.integer(core::kDraws.key, core::kDraws.lo, core::kDraws.hi));
  if (f.has(core::kConeEdges.key))
    p.cone_edges = static_cast<int>(f.integer(core::kConeEdges.key, core::kConeEdges.lo, core::kConeEdges.hi));
  const auto method = core::parse_quality_method(f.string_or("quality_method", std::string(core::to_string(p.quality_method))));
  if (!method) f.fail("quality_method", std::string("expected ") + core::kQualityMethodNames);
  p.quality_method = *method;
  f.finish();
  return p;
}

static json finite_or_null(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }

std::string params_to_json(const core::Params& p) {
  json j{{"format", "pinch-params"}, {"version", 1}, {"delta_d", p.delta_d}, {"epsilon", p.epsilon},
         {"rho", {p.rho[0], p.rho[1], p.rho[2]}}, {"alpha", p.alpha}, {"mu", p.mu}, {"cone_edges", p.cone_edges},
         {"quality_method", core::to_string(p.quality_method)}, {"average_radius", finite_or_null(p.average_radius)}, {"delta_theta", finite_or_null(p.delta_theta)},
         {"delta_phi", finite_or_null(p.delta_phi)}, {"draws", p.draws}};
  // the load and Monte-Carlo rows of the table, in its order
  for (const core::RealParam& r : core::kRealParams)
    if (!j.contains(r.key)) j[r.key] = finite_or_null(p.*r.field);
  return j.dump(2) + "\n";
}

core::Skeleton read_skeleton(const std::string& path) { return parse_skeleton(core::read_file(path), path); }
core::Params read_params(const std::string& path) { return parse_params(core::read_file(path), path); }
void write_skeleton(const std::string& path, const core::Skeleton& s) { core::write_file_atomically(path, skeleton_to_json(s)); }

}  // namespace pinch::io
