// The grasps and the hand of a database as the field's formats take them (field_export.h).
#include "field_export.h"

#include <algorithm>
#include <nlohmann/json.hpp>
#include <numeric>

#include "pinch/core/error.h"
#include "pinch/describe/gripper_file.h"
#include "pinch/grasp/measures.h"
#include "pinch/io/mesh_import.h"

namespace pinch::cli {

namespace {
using nlohmann::json;

Eigen::Isometry3d pose_of(const json& p) {
  const auto& t = p.at("xyz_mm");
  const auto& q = p.at("quaternion_wxyz");
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::Quaterniond(q[0].get<double>(), q[1].get<double>(), q[2].get<double>(), q[3].get<double>()).normalized().toRotationMatrix();
  T.translation() = Eigen::Vector3d(t[0].get<double>(), t[1].get<double>(), t[2].get<double>());
  return T;
}

// the box gripper as `pinch describe-gripper --write-urdf` writes it: root link "palm" at G, finger_1_joint (and
// finger_2_joint mimicking it) from 0 to half the opening
io::ExportHand box_hand(const core::GripperSpec& g) {
  io::ExportHand h;
  h.name = g.name;
  h.joints = {"finger_1_joint"};
  h.open = {0.5 * g.max_opening * 1e-3};
  h.closed = {0.0};
  return h;
}

// a described hand: its root link, G in it and the TCP from what the model derived; joints in ROS units
io::ExportHand described_hand(const core::GripperSpec& g, const json& file, const std::string& database) {
  io::ExportHand h;
  h.name = g.name;
  try {
    const json& d = file.at("derived");
    h.base_link = d.at("root_link").get<std::string>();
    h.gripper_T_base = pose_of(d.at("root_T_gripper")).inverse();
    if (!d.at("gripper_T_tcp").is_null()) h.gripper_T_tcp = pose_of(d.at("gripper_T_tcp"));
    h.min_opening = d.at("min_opening").get<double>();
    h.prismatic = file.value("closing", std::string("prismatic")) == "prismatic";
    const double unit = h.prismatic ? 1e-3 : 1.0;  // the gripper file's joints are in mm or rad
    for (const auto& [name, v] : d.at("open").items()) {
      h.joints.push_back(name);
      h.open.push_back(v.get<double>() * unit);
      h.closed.push_back(d.at("closed").at(name).get<double>() * unit);
    }
  } catch (const json::exception& e) {
    throw core::InputError(database, "inputs/gripper.derived", std::string("unreadable: ") + e.what());
  }
  return h;
}

io::ExportHand hand_of(const core::GraspSet& set, const std::string& database) {
  const core::GripperSpec g = describe::parse_gripper_file(set.gripper_json, database + " (gripper)", ".");
  io::ExportHand h = g.meshes ? described_hand(g, json::parse(set.gripper_json), database) : box_hand(g);
  h.max_opening = g.max_opening;
  h.finger_width = g.finger_width;
  h.insertion_depth = g.insertion_depth;
  h.pad_length = g.pad_length;
  return h;
}

const std::vector<double>& measure_values(const core::GraspSet& set, const std::string& name, const std::string& database,
                                          const char* flag) {
  const std::vector<double>* v = set.scores.values(name);
  if (!v) throw core::InputError(database, flag, "the database has no measure '" + name + "' (it has " + grasp::measure_names() + " when scored)");
  return *v;
}

// the jaw gap when the pads touch: the contacts' spread along G's x
double contact_width(const core::GraspSet& set, const core::GraspSample& g) {
  double lo = 0, hi = 0;
  const Eigen::Isometry3d gripper_T_part = g.pose.inverse();
  for (std::uint32_t k = 0; k < g.contact_count; ++k) {
    const double x = (gripper_T_part * set.contacts[g.contact_begin + k].point).x();
    lo = k ? std::min(lo, x) : x, hi = k ? std::max(hi, x) : x;
  }
  return hi - lo;
}
}  // namespace

io::FieldExport field_export(const core::GraspSet& set, const std::string& database, const FieldExportOptions& o) {
  if (!set.scores.present()) throw core::InputError(database, "quality", "the database is not scored: run pinch generate");
  const std::vector<double>& score = measure_values(set, o.score, database, "--score");
  const std::vector<double>& success = measure_values(set, o.success_measure, database, "--success-measure");
  io::FieldExport e;
  e.database = database;
  e.part_file = set.part_file;
  e.part_file_to_metre = io::scale_of(io::parse_units(set.part_units, "inputs/part_units")) * 1e-3;
  e.mass = set.scores.mass;
  e.centre_of_mass = set.centre_of_mass;
  e.density = json::parse(set.params_json).value("density", 0.0);
  e.friction = set.scores.mu;
  e.hand = hand_of(set, database);
  e.score_name = o.score;
  char rule[160];
  std::snprintf(rule, sizeof rule, "%s >= %g (Pinch's measure, not a simulated pick)", o.success_measure.c_str(), o.success_threshold);
  e.success_rule = rule;
  std::vector<int> chosen;
  for (std::size_t i = 0; i < set.samples.size(); ++i)
    if (set.samples[i].status == core::GraspStatus::kContacts) chosen.push_back(static_cast<int>(i));
  std::stable_sort(chosen.begin(), chosen.end(), [&](int a, int b) { return score[a] > score[b]; });
  if (o.limit > 0 && chosen.size() > o.limit) chosen.resize(o.limit);
  for (int i : chosen)
    e.grasps.push_back({i, set.samples[i].pose, contact_width(set, set.samples[i]), score[i], success[i] >= o.success_threshold});
  return e;
}

}  // namespace pinch::cli
