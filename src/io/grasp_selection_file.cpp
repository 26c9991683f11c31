// JSON reader and writer of selected grasp sets.
#include "pinch/io/grasp_selection_file.h"

#include "pinch/io/json_fields.h"
#include "pinch/core/grasp_set.h"
#include "pinch/core/atomic_file.h"
#include "pinch/io/sha256.h"

namespace pinch::io {
namespace {

nlohmann::json row_major(const Eigen::Isometry3d& T) {
  nlohmann::json t = nlohmann::json::array();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) t.push_back(T.matrix()(r, c));
  return t;
}

/// A rigid 4×4 transform of 16 row-major numbers, or `fields`' one-line error naming `field`.
Eigen::Isometry3d rigid_transform(const nlohmann::json& t, const JsonFields& fields, const std::string& field) {
  if (!t.is_array() || t.size() != 16) fields.fail(field, "expected 16 numbers (row-major 4x4)");
  Eigen::Matrix4d m;
  for (int k = 0; k < 16; ++k) {
    if (!t[k].is_number()) fields.fail(field, "expected numbers");
    m(k / 4, k % 4) = t[k].get<double>();
  }
  const Eigen::Matrix3d R = m.topLeftCorner<3, 3>();
  if (!m.allFinite() || (R.transpose() * R - Eigen::Matrix3d::Identity()).norm() > 1e-6 || R.determinant() < 0 ||
      (m.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).norm() > 1e-12)
    fields.fail(field, "not a rigid transform");
  Eigen::Isometry3d T;
  T.matrix() = m;
  return T;
}

}  // namespace

void write_grasp_selection(const std::string& path, const GraspSelection& s) {
  nlohmann::json j{{"format", "pinch-grasp-set"}, {"version", 1}, {"units", "mm"}, {"frame", "part"},
                   {"conventions", core::kGraspConventions}, {"rule", s.rule}};
  j["source"] = {{"database", s.database}, {"database_sha256", s.database_sha256}, {"part_file", s.part_file},
                 {"part_sha256", s.part_sha256}};
  j["gripper"] = nlohmann::json::parse(s.gripper_json.empty() ? "{}" : s.gripper_json);
  if (!s.symmetries.empty()) {
    j["symmetries"] = nlohmann::json::array();  // grasps[i].symmetry k: pose = symmetries[k - 1] · the generated pose
    for (const auto& S : s.symmetries) j["symmetries"].push_back(row_major(S));
  }
  j["grasps"] = nlohmann::json::array();
  for (const auto& g : s.grasps) {
    j["grasps"].push_back({{"index", {g.index.segment, g.index.i_d, g.index.i_theta, g.index.i_phi}},
                           {"transform", row_major(g.pose)}, {"q", g.q}, {"r", g.r}, {"Q", g.Q}});
    if (g.lambda >= 0.0) j["grasps"].back()["lambda"] = g.lambda;
    if (g.symmetry > 0) j["grasps"].back()["symmetry"] = g.symmetry;
    for (const auto& [name, value] : g.measures) j["grasps"].back()["measures"][name] = value;
  }
  core::write_file_atomically(path, j.dump(1) + "\n");
}

GraspSelection read_grasp_selection(const std::string& path) {
  const nlohmann::json j = parse_json(core::read_file(path), path);
  JsonFields f(j, path);
  f.expect_part_frame_header("pinch-grasp-set");
  f.string_or("conventions", "");
  GraspSelection s;
  s.rule = f.string_or("rule", "");
  if (f.has("source")) {
    JsonFields src(f.raw("source"), path, "source");
    s.database = src.string_or("database", "");
    s.database_sha256 = src.string_or("database_sha256", "");
    s.part_file = src.string_or("part_file", "");
    s.part_sha256 = src.string_or("part_sha256", "");
    src.finish();
  }
  if (f.has("gripper")) s.gripper_json = f.raw("gripper").dump();
  if (f.has("symmetries")) {
    const auto& list = f.raw("symmetries");
    if (!list.is_array() || list.size() > 64) f.fail("symmetries", "expected an array of at most 64 transforms");
    for (std::size_t k = 0; k < list.size(); ++k) s.symmetries.push_back(rigid_transform(list[k], f, "symmetries[" + std::to_string(k) + "]"));
  }
  const auto& list = f.raw("grasps");
  if (!list.is_array() || list.size() > 1000000) f.fail("grasps", "expected an array of at most 1000000 grasps");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string prefix = "grasps[" + std::to_string(i) + "]";
    JsonFields g(list[i], path, prefix);
    SelectedGrasp e;
    const auto& idx = g.raw("index");
    if (!idx.is_array() || idx.size() != 4) g.fail("index", "expected [segment, i_d, i_theta, i_phi]");
    for (const auto& v : idx)
      if (!v.is_number_integer() || v.get<long>() < 0 || v.get<long>() > 100000000) g.fail("index", "expected non-negative integers");
    e.index = {idx[0].get<int>(), idx[1].get<int>(), idx[2].get<int>(), idx[3].get<int>()};
    e.pose = rigid_transform(g.raw("transform"), g, "transform");
    e.q = g.number("q", 0.0, 1e12);
    e.r = g.number("r", 0.0, 1e300);
    e.Q = g.number("Q", 0.0, 1.0 + 1e-12);
    e.lambda = g.number_or("lambda", -1.0, 0.0, 1e12);
    if (g.has("symmetry")) e.symmetry = static_cast<int>(g.integer("symmetry", 0, static_cast<long>(s.symmetries.size())));
    if (g.has("measures")) {
      JsonFields m(g.raw("measures"), path, prefix + ".measures");
      for (const auto& [name, value] : g.raw("measures").items()) e.measures.emplace_back(name, m.number(name, -1e300, 1e300));
      m.finish();
    }
    g.finish();
    s.grasps.push_back(e);
  }
  f.finish();
  return s;
}

GraspSelection make_selection(const core::GraspSet& set, const std::vector<std::size_t>& chosen, const std::string& database,
                              const std::string& rule) {
  GraspSelection sel;
  sel.database = database;
  if (!database.empty()) sel.database_sha256 = sha256_file(database);
  sel.part_file = set.part_file;
  sel.part_sha256 = set.part_sha256;
  sel.gripper_json = set.gripper_json;
  sel.rule = rule;
  for (std::size_t i : chosen) {
    sel.grasps.push_back({set.samples[i].index, set.samples[i].pose, set.scores.q[i], set.scores.r[i], set.scores.Q[i],
                          set.scores.lambda.empty() ? -1.0 : set.scores.lambda[i], {}});
    for (const auto& [name, values] : set.scores.columns) sel.grasps.back().measures.emplace_back(name, values[i]);
  }
  return sel;
}

}  // namespace pinch::io
