// pinch select: the top share of the robust grasps by Q (or another measure of the registry), written as the small grasp-set file used online.
#include <iostream>
#include <nlohmann/json.hpp>

#include "pinch/core/error.h"
#include "pinch/grasp/measures.h"
#include "pinch/grasp/select.h"
#include "pinch/io/grasp_db.h"
#include "pinch/io/grasp_selection_file.h"
#include "pinch/io/sha256.h"
#include "pinch/grasp/diagnosis.h"
#include "pinch/sensing/pose_estimation.h"
#include "part_args.h"
#include "verbs.h"

namespace pinch::cli {

namespace {

/// The part the database was generated from, as it was read then, and the set closed under its symmetries.
void close_under_part_symmetries(io::GraspSelection& sel, const core::GraspSet& set, const std::string& db) {
  PartArgs args;
  args.units = set.part_units.empty() ? "auto" : set.part_units;
  const geom::Part part = args.load_recorded(set.part_file, set.part_sha256, db, "/inputs/part_sha256", "database");
  core::close_under_symmetries(sel, sensing::part_symmetries(part.mesh));
}

}  // namespace

void add_select(CLI::App& app) {
  struct Opts { std::string db, top = "10%", by = "Q", output; bool json = false, symmetric = false; };
  auto o = std::make_shared<Opts>();
  CLI::App* sub = app.add_subcommand("select", "Write the top grasps by Q (the online set {G}) from a scored database");
  sub->add_option("database", o->db, "grasp database (HDF5) written by generate")->required();
  sub->add_option("--top", o->top, "share of the robust grasps (\"10%\") or a count (\"428\")")->capture_default_str();
  sub->add_option("--by", o->by, "the measure to rank by: " + grasp::measure_names())->capture_default_str();
  sub->add_option("--output,-o", o->output, "grasp-set JSON to write")->required();
  sub->add_flag("--symmetric", o->symmetric, "close the set under the part's symmetries: each grasp followed by its "
                                             "images on the part turned onto itself (the part file the database records)");
  sub->add_flag("--json", o->json, "machine-readable summary");
  sub->callback([o] {
    const core::GraspSet set = io::read_grasp_db(o->db);
    if (!set.scores.present()) throw core::InputError(o->db, "/grasps/quality", "the database has no quality scores");
    if (!grasp::find_measure(o->by))
      throw core::InputError("", "--by", "unknown measure \"" + o->by + "\": expected one of " + grasp::measure_names());
    if (!set.scores.values(o->by))
      throw core::InputError(o->db, "/grasps/measures/" + o->by,
                             "the database has no " + o->by + (o->by == "p_hold" ? " (generate it with --draws N)" :
                                                               " (regenerate it with this Pinch)"));
    std::vector<std::size_t> chosen;
    std::string rule;
    const std::size_t robust = set.scores.count(core::GraspScores::kRobust);
    try {
      if (!o->top.empty() && o->top.back() == '%') {
        const double pct = std::stod(o->top.substr(0, o->top.size() - 1));
        if (!(pct > 0.0 && pct <= 100.0)) throw std::invalid_argument("range");
        chosen = core::top_by_measure(set, o->by, pct);
        rule = "top " + o->top + " of " + std::to_string(robust) + " robust grasps by " + o->by;
      } else {
        const long n = std::stol(o->top);
        if (n <= 0) throw std::invalid_argument("range");
        chosen = core::top_count_by_measure(set, o->by, static_cast<std::size_t>(n));
        rule = "top " + std::to_string(chosen.size()) + " of " + std::to_string(robust) + " robust grasps by " + o->by;
      }
    } catch (const std::logic_error&) {
      throw core::InputError("", "--top", "expected a share such as 10% (0 < share <= 100) or a positive count");
    }
    if (chosen.empty())
      throw core::InputError(o->db, "/grasps/quality/flags", "no robust grasp to select (" +
                                                              grasp::explain_no_robust(set, set.scores.rho) + ")");
    io::GraspSelection sel = io::make_selection(set, chosen, o->db, rule);
    if (o->symmetric) close_under_part_symmetries(sel, set, o->db);
    io::write_grasp_selection(o->output, sel);
    if (o->json) {
      std::cout << nlohmann::json{{"selected", chosen.size()}, {"robust", robust}, {"rule", sel.rule}, {"output", o->output},
                                  {"grasps", sel.grasps.size()}, {"symmetries", sel.symmetries.size()},
                                  {"paper", {{"robust", 4284}, {"selected", 428}}}}.dump(2) << "\n";
    } else {
      std::printf("selected    %zu grasps: %s (paper: 10%% of 4284 gave 428)\n", chosen.size(), rule.c_str());
      if (o->symmetric) std::printf("symmetric   %zu grasps with their images under the part's turns onto itself (%zu)\n", sel.grasps.size(), sel.symmetries.size());
      std::printf("wrote       %s\n", o->output.c_str());
    }
  });
}

}  // namespace pinch::cli
