// pinch export: a grasp database in the formats of kExportFormats (JSON and CSV for people and scripts).
#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "pinch/core/param_table.h"
#include <sstream>

#include "pinch/core/error.h"
#include "pinch/grasp/load_resistance.h"
#include "pinch/grasp/quality.h"
#include "pinch/io/atomic_file.h"
#include "pinch/io/grasp_db.h"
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

// The export formats: a new one is a writer above and its row here (its name is the --format choice)
struct ExportFormat {
  const char* name;
  const char* what;
  std::string (*write)(const core::GraspSet&);
};
constexpr ExportFormat kExportFormats[] = {
    {"json", "every grasp with its pose, contacts and measures, and the database's inputs (pinch-grasp-export 1)", to_json},
    {"csv", "one row per grasp: pose, q, r, Q, lambda and every registered measure", to_csv},
};
}  // namespace

void add_export(CLI::App& app) {
  struct Opts { std::string db, format = "json", output; };
  auto o = std::make_shared<Opts>();
  std::vector<std::string> names;
  std::string help;
  for (const ExportFormat& f : kExportFormats) names.push_back(f.name), help += std::string(help.empty() ? "" : "; ") + f.name + ": " + f.what;
  CLI::App* sub = app.add_subcommand("export", "Write a grasp database in another format (" + CLI::detail::join(names, ", ") + ")");
  sub->add_option("database", o->db, "grasp database (HDF5)")->required();
  sub->add_option("--format,-f", o->format, help)->check(CLI::IsMember(names))->capture_default_str();
  sub->add_option("--output,-o", o->output, "file to write")->required();
  sub->callback([o] {
    const core::GraspSet set = io::read_grasp_db(o->db);
    for (const ExportFormat& f : kExportFormats)
      if (o->format == f.name) io::write_file_atomically(o->output, f.write(set));
  });
}

}  // namespace pinch::cli
