// pinch export: a grasp database in the formats of kExportFormats (JSON and CSV for people and scripts).
#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "pinch/core/param_table.h"
#include <sstream>

#include "pinch/core/error.h"
#include "pinch/grasp/load_resistance.h"
#include "pinch/grasp/quality.h"
#include "pinch/core/atomic_file.h"
#include "pinch/io/grasp_db.h"
#include "field_export.h"
#include <filesystem>
#include "verbs.h"

namespace pinch::cli {

namespace {
nlohmann::json vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

std::string to_json(const core::GraspSet& set) {
  nlohmann::json j{{"format", "pinch-grasp-export"}, {"version", 1}, {"conventions", core::kGraspConventions},
                   {"generator", set.generator}};
  j["inputs"] = {{"part_file", set.part_file}, {"part_sha256", set.part_sha256}, {"part_units", set.part_units},
                 {"skeleton", nlohmann::json::parse(set.skeleton_json)}, {"gripper", nlohmann::json::parse(set.gripper_json)},
                 {"params", nlohmann::json::parse(set.params_json)}, {"centre_of_mass", vec(set.centre_of_mass)},
                 {"max_radius", set.max_radius}};
  j["grid"] = {{"delta_d", set.grid.delta_d}, {"delta_theta", set.grid.delta_theta}, {"delta_phi", set.grid.delta_phi},
               {"average_radius", set.grid.average_radius}, {"n_theta", set.grid.n_theta}, {"n_phi", set.grid.n_phi},
               {"n_d", set.grid.n_d}};
  const auto& sc = set.scores;
  if (sc.present())
    j["quality"] = {{"method", core::to_string(sc.method)}, {"mu", sc.mu}, {"cone_edges", sc.cone_edges}, {"torque_scale", sc.torque_scale},
                    {"alpha", sc.alpha}, {"rho", sc.rho}};
  auto& list = j["grasps"] = nlohmann::json::array();
  for (std::size_t i = 0; i < set.samples.size(); ++i) {
    const auto& g = set.samples[i];
    const Eigen::Quaterniond q(g.pose.linear());
    nlohmann::json contacts = nlohmann::json::array();
    for (std::uint32_t k = 0; k < g.contact_count; ++k) {
      const auto& c = set.contacts[g.contact_begin + k];
      contacts.push_back({{"point", vec(c.point)}, {"normal", vec(c.normal)}, {"finger", c.finger}});
    }
    list.push_back({{"index", {g.index.segment, g.index.i_d, g.index.i_theta, g.index.i_phi}},
                    {"d", g.d}, {"theta", g.theta}, {"phi", g.phi}, {"position", vec(g.pose.translation())},
                    {"quaternion_wxyz", {q.w(), q.x(), q.y(), q.z()}}, {"status", core::to_string(g.status)},
                    {"contacts", contacts}});
    if (sc.present()) {
      auto& e = list.back();
      e["q"] = sc.q[i];
      e["r"] = sc.r[i];
      e["Q"] = sc.Q[i];
      e["q_reason"] = grasp::to_string(static_cast<grasp::QualityReason>(sc.reason[i]));
      e["robust"] = (sc.flags[i] & core::GraspScores::kRobust) != 0;
      if (!sc.lambda.empty()) {
        e["lambda"] = sc.lambda[i];
        e["binding"] = grasp::name(static_cast<grasp::BindingLimit>(sc.binding[i]));
      }
      for (const auto& [name, values] : sc.columns) e[name] = values[i];
    }
  }
  return j.dump(1) + "\n";
}

std::string to_csv(const core::GraspSet& set) {
  std::ostringstream s;
  s.precision(10);
  s << "# pinch grasp export v1; " << core::kGraspConventions << "\n";
  s << "# part " << set.part_file << " sha256 " << set.part_sha256 << "; params " << nlohmann::json::parse(set.params_json).dump() << "\n";
  const auto& sc = set.scores;
  s << "segment,i_d,i_theta,i_phi,d_mm,theta_rad,phi_rad,x_mm,y_mm,z_mm,qw,qx,qy,qz,status,q,r,Q,q_reason,robust,n_contacts,"
       "contacts(x y z nx ny nz finger;...),lambda,binding";
  for (const auto& [name, values] : sc.columns) s << ',' << name;
  s << '\n';
  for (std::size_t i = 0; i < set.samples.size(); ++i) {
    const auto& g = set.samples[i];
    const Eigen::Quaterniond q(g.pose.linear());
    const Eigen::Vector3d t = g.pose.translation();
    s << g.index.segment << ',' << g.index.i_d << ',' << g.index.i_theta << ',' << g.index.i_phi << ',' << g.d << ','
      << g.theta << ',' << g.phi << ',' << t.x() << ',' << t.y() << ',' << t.z() << ',' << q.w() << ',' << q.x() << ','
      << q.y() << ',' << q.z() << ',' << core::to_string(g.status) << ',';
    if (sc.present())
      s << sc.q[i] << ',' << sc.r[i] << ',' << sc.Q[i] << ',' << grasp::to_string(static_cast<grasp::QualityReason>(sc.reason[i]))
        << ',' << ((sc.flags[i] & core::GraspScores::kRobust) ? 1 : 0) << ',';
    else
      s << ",,,,,";
    s << g.contact_count << ',';
    for (std::uint32_t k = 0; k < g.contact_count; ++k) {
      const auto& c = set.contacts[g.contact_begin + k];
      s << (k ? ";" : "") << c.point.x() << ' ' << c.point.y() << ' ' << c.point.z() << ' ' << c.normal.x() << ' '
        << c.normal.y() << ' ' << c.normal.z() << ' ' << int(c.finger);
    }
    if (!sc.lambda.empty()) s << ',' << sc.lambda[i] << ',' << grasp::name(static_cast<grasp::BindingLimit>(sc.binding[i]));
    else s << ",,";
    for (const auto& [name, values] : sc.columns) s << ',' << values[i];
    s << '\n';
  }
  return s.str();
}

// the field's formats that cannot hold a comment get a sidecar OUTPUT.pinch.json saying what made them
void write_with_sidecar(const std::string& path, const std::string& bytes, const io::FieldExport& e, const char* format,
                        const char* frame) {
  core::write_file_atomically(path, bytes);
  const nlohmann::json about{{"format", "pinch-export-about"}, {"version", 1}, {"export_format", format}, {"database", e.database},
                             {"part_file", e.part_file}, {"gripper", e.hand.name}, {"grasps", e.grasps.size()},
                             {"order", "best first by " + e.score_name}, {"score", e.score_name}, {"success", e.success_rule},
                             {"frame", frame}};
  core::write_file_atomically(path + ".pinch.json", about.dump(2) + "\n");
}

void write_graspnet(const std::string& path, const io::FieldExport& e) {
  write_with_sidecar(path, io::graspnet_npy(e), e, "graspnet",
                     "graspnetAPI GraspGroup rows in the part frame (mesh axes), m: x approach, y closing, t the grasp point, "
                     "depth = grasp point to fingertips, height = finger width, width = jaw gap at the contacts; float32");
}
void write_vgn(const std::string& path, const io::FieldExport& e) {
  write_with_sidecar(path, io::vgn_csv(e), e, "vgn",
                     "VGN/GIGA rows: the TCP's pose in the part frame (mesh axes), m, quaternion x, y, z, w; y closing, "
                     "z approach; width = jaw gap at the contacts; label = the success rule");
}
void write_acronym(const std::string& path, const io::FieldExport& e) { io::write_acronym(path, e); }
void write_moveit(const std::string& path, const io::FieldExport& e) { core::write_file_atomically(path, io::moveit_grasps_yaml(e)); }
void write_moveit_gripper(const std::string& path, const io::FieldExport& e) {
  core::write_file_atomically(path, io::moveit_gripper_yaml(e));
}
void write_graspit(const std::string& path, const io::FieldExport& e) { core::write_file_atomically(path, io::graspit_world_xml(e)); }

// The export formats: a new one is a writer above and its row here (its name is the --format choice). Pinch's own
// take the whole database; the field's take its grasps with contacts, best first, as field_export makes them.
struct ExportFormat {
  const char* name;
  const char* what;
  std::string (*own)(const core::GraspSet&);
  void (*field)(const std::string&, const io::FieldExport&);
};
constexpr ExportFormat kExportFormats[] = {
    {"json", "every grasp with its pose, contacts and measures, and the database's inputs (pinch-grasp-export 1)", to_json, nullptr},
    {"csv", "one row per grasp: pose, q, r, Q, lambda and every registered measure", to_csv, nullptr},
    {"acronym", "ACRONYM HDF5: grasps/transforms (m, the hand's base link), object_in_gripper from the success rule", nullptr, write_acronym},
    {"graspnet", "graspnetAPI GraspGroup .npy (N x 17 float32, m)", nullptr, write_graspnet},
    {"moveit", "moveit_msgs/Grasp list as YAML (grasp_pose of the base link, m, quaternion x y z w)", nullptr, write_moveit},
    {"moveit-gripper", "a MoveIt Grasps end-effector config (grasp_data YAML) for the database's gripper", nullptr, write_moveit_gripper},
    {"graspit", "a GraspIt! world XML: the part, one robot per grasp (fullTransform in mm, w first, dofValues)", nullptr, write_graspit},
    {"vgn", "VGN/GIGA CSV: scene_id,qx,qy,qz,qw,x,y,z,width,label (the TCP, m)", nullptr, write_vgn},
};

struct Opts {
  std::string db, format = "json", output, frame_id = "part", scene_id, graspit_robot;
  int object_id = 0;
  FieldExportOptions field;
};

void run_export(const Opts& o) {
  const core::GraspSet set = io::read_grasp_db(o.db);
  for (const ExportFormat& f : kExportFormats) {
    if (o.format != f.name) continue;
    if (f.own) return core::write_file_atomically(o.output, f.own(set));
    io::FieldExport e = field_export(set, o.db, o.field);
    e.frame_id = o.frame_id;
    e.scene_id = o.scene_id.empty() ? std::filesystem::path(set.part_file).stem().string() : o.scene_id;
    e.object_id = o.object_id;
    e.graspit_robot = o.graspit_robot.empty() ? "models/robots/pinch_gripper/pinch_gripper.xml" : o.graspit_robot;
    f.field(o.output, e);
    std::printf("exported    %zu grasps of %s as %s to %s\n", e.grasps.size(), o.db.c_str(), f.name, o.output.c_str());
  }
}
}  // namespace

void add_export(CLI::App& app) {
  auto o = std::make_shared<Opts>();
  std::vector<std::string> names;
  std::string help;
  for (const ExportFormat& f : kExportFormats) names.push_back(f.name), help += std::string(help.empty() ? "" : "; ") + f.name + ": " + f.what;
  CLI::App* sub = app.add_subcommand("export", "Write a grasp database in another format (" + CLI::detail::join(names, ", ") + ")");
  sub->add_option("database", o->db, "grasp database (HDF5)")->required();
  sub->add_option("--format,-f", o->format, help)->check(CLI::IsMember(names))->capture_default_str();
  sub->add_option("--output,-o", o->output, "file to write")->required();
  sub->add_option("--score", o->field.score, "field formats: the measure written as score or quality, and the order")->capture_default_str();
  sub->add_option("--success-measure", o->field.success_measure, "field formats: success (ACRONYM, VGN) is this measure >= the threshold")
      ->capture_default_str();
  sub->add_option("--success-threshold", o->field.success_threshold, "field formats: see --success-measure")->capture_default_str();
  sub->add_option("--limit", o->field.limit, "field formats: the best this many grasps by --score (0: every grasp with contacts)")
      ->capture_default_str();
  sub->add_option("--frame-id", o->frame_id, "moveit: grasp_pose's header frame_id (the part's frame)")->capture_default_str();
  sub->add_option("--scene-id", o->scene_id, "vgn: scene_id (default: the part file's name)");
  sub->add_option("--object-id", o->object_id, "graspnet: object_id")->capture_default_str();
  sub->add_option("--graspit-robot", o->graspit_robot, "graspit: the hand's GraspIt! robot XML (default models/robots/pinch_gripper/pinch_gripper.xml)");
  sub->callback([o] { run_export(*o); });
}

}  // namespace pinch::cli
