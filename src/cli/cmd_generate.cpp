// pinch generate: dense grasp sampling along the skeleton into an HDF5 grasp database, with the Table II counts.
#include <csignal>
#include <sys/resource.h>
#include <iostream>
#include <nlohmann/json.hpp>

#include "pinch/describe/gripper_file.h"
#include "pinch/core/error.h"
#include "pinch/core/param_table.h"
#include "pinch/core/short_number.h"
#include "pinch/grasp/contact_patch.h"
#include "pinch/grasp/generate.h"
#include "pinch/grasp/sampling_grid.h"
#include "pinch/grasp/hold_probability.h"
#include "pinch/grasp/score.h"
#include "pinch/io/grasp_db.h"
#include "pinch/io/json_files.h"
#include "progress.h"
#include "part_args.h"
#include "pinch/grasp/diagnosis.h"
#include "verbs.h"

namespace pinch::cli {

namespace {
// the process's peak resident set so far (Linux reports kilobytes)
double peak_memory_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;
}
}  // namespace

namespace {
std::atomic<bool> g_interrupted{false};
// robust grasps with λ >= 1
std::size_t holding_robust(const core::GraspSet& set) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < set.samples.size(); ++i)
    n += (set.scores.flags[i] & core::GraspScores::kRobust) && set.scores.lambda[i] >= 1.0;
  return n;
}
std::string fmt(double v) { return core::short_number(v, 3); }
void on_signal(int) { g_interrupted = true; }

struct Opts {
  CLI::App* sub = nullptr;
  std::string part, skeleton, gripper, params, output;
  PartArgs part_args;
  std::array<double, core::kRealParams.size()> flags{};  ///< one per row of the parameter table
  std::string quality;
  int draws = -1;  ///< --draws; -1: the params file's (default 0)
  int threads = 0;
  bool json = false;
};

core::Params resolve_params(const Opts& o) {
  core::Params p = o.params.empty() ? core::Params{} : io::read_params(o.params);
  for (std::size_t k = 0; k < core::kRealParams.size(); ++k) {
    const core::RealParam& r = core::kRealParams[k];
    if (o.sub->count(r.flag) == 0) continue;
    // a flag is a value, never "derive it": NaN is refused even where a file's null means that
    if (const auto why = core::why_not(r, o.flags[k], false)) throw core::InputError("", r.flag, *why);
    p.*r.field = o.flags[k];
  }
  if (o.draws >= 0) {
    if (const auto why = core::why_not(core::kDraws, o.draws)) throw core::InputError("", "--draws", *why);
    p.draws = o.draws;
  } else if (o.sub->count("--draws")) {
    throw core::InputError("", "--draws", *core::why_not(core::kDraws, o.draws));
  }
  if (!o.quality.empty()) p.quality_method = *core::parse_quality_method(o.quality);
  return p;
}
}  // namespace

namespace {
// the inputs as read and checked, with the warnings to print before sampling
struct Inputs {
  core::Params params;
  core::GripperSpec gripper;
  geom::Part part;
  core::Skeleton skeleton;
  std::vector<std::string> warnings;
};

Inputs read_inputs(const Opts& o) {
  Inputs in;
  in.params = resolve_params(o);
  in.gripper = describe::read_gripper_file(o.gripper);
  in.part = o.part_args.load(o.part, in.gripper.max_opening);
  in.skeleton = io::read_skeleton(o.skeleton);
  in.warnings = in.part.warnings;
  for (auto& w : in.warnings) w = in.part.file + ": " + w;
  for (const auto& w : grasp::check_skeleton(in.part, in.skeleton, in.params, o.skeleton)) in.warnings.push_back(w);
  // before sampling: a part the gripper cannot close on anywhere is refused at once, with the units that would fit
  if (const grasp::FitCheck fit = grasp::check_fit(in.part, in.skeleton, in.gripper, in.params); !fit.fits && std::isfinite(fit.narrowest))
    throw core::InputError(o.gripper, "max_opening",
                           "the gripper closes on the part nowhere along the skeleton: the narrowest section is " +
                           fmt(fit.narrowest) + " mm wide, the opening " + fmt(in.gripper.max_opening) + " mm (" +
                           std::to_string(fit.poses) + " poses checked; " + o.part + " read in " +
                           io::units_name(in.part.units) + ")" + (fit.advice.empty() ? std::string() : "; " + fit.advice));
  return in;
}

// the scored set and what it took
struct Generated {
  core::GraspSet set;
  grasp::PhaseTimes times;
  double seconds = 0.0, quality_seconds = 0.0;
};

// sample, score and (with draws) estimate p_hold, with progress bars; Ctrl-C leaves the output untouched
Generated generate_and_score(const Opts& o, const Inputs& in) {
  Progress bar("generate", "positions", !o.json);
  grasp::GenerateOptions options;
  options.threads = o.threads;
  options.progress = [&bar](std::size_t done, std::size_t total) { bar.update(done, total); };
  options.cancel = &g_interrupted;
  auto old_int = std::signal(SIGINT, on_signal);
  auto old_term = std::signal(SIGTERM, on_signal);
  Generated r;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    r.set = grasp::generate_grasps(in.part, in.skeleton, in.gripper, in.params, options, &r.times);
    io::record_inputs(r.set, io::units_name(in.part.units), in.skeleton, in.gripper, in.params);
    bar.finish();
    Progress qbar("quality", "grasps", !o.json);
    options.progress = [&qbar](std::size_t done, std::size_t total) { qbar.update(done, total); };
    const auto tq = std::chrono::steady_clock::now();
    grasp::score_grasps(r.set, in.params, options, &r.times);
    r.set.scores.columns.emplace_back("lambda_patch", grasp::lambda_patch(in.part, in.gripper, in.params, r.set, options.threads));
    if (in.params.draws > 0) {
      Progress mbar("p_hold", "robust grasps", !o.json);
      options.progress = [&mbar](std::size_t done, std::size_t total) { mbar.update(done, total); };
      r.set.scores.columns.emplace_back("p_hold", grasp::hold_probability(in.part, in.gripper, in.params, r.set, options));
      mbar.finish();
    }
    r.quality_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - tq).count();
  } catch (const grasp::Cancelled&) {
    bar.finish();
    std::cerr << "pinch: interrupted; " << o.output << " was left as it was\n";
    std::exit(130);
  }
  std::signal(SIGINT, old_int);
  std::signal(SIGTERM, old_term);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  bar.finish();
  return r;
}

// a set with no contacts is an error; a widened grid and a set without robust grasps are warnings
void check_result(const Opts& o, const Inputs& in, const core::GraspSet& set, std::vector<std::string>& warnings) {
  if (set.count(core::GraspStatus::kContacts) == 0) {
    const std::size_t collide = set.count(core::GraspStatus::kCollision), too_wide = set.count(core::GraspStatus::kTooWide);
    const std::size_t flat = set.count(core::GraspStatus::kOneSided);
    // sections with no width along the pinch are a sheet's own fault, not the gripper's
    const bool sheet = flat > collide + too_wide && in.part.report.boundary_edges > 0;
    const std::string counts = " (" + std::to_string(set.samples.size()) + " samples: " + std::to_string(collide) +
                               " collide, " + std::to_string(too_wide) + " too wide, " +
                               std::to_string(set.count(core::GraspStatus::kEmpty)) + " with nothing between the fingers, " +
                               std::to_string(flat) + " touching one finger only)";
    if (sheet)
      throw core::InputError(o.part, "mesh", "an open surface with no thickness: the pads find nothing to squeeze anywhere "
                                             "along the skeleton" + counts + "; export the part as a closed solid");
    throw core::InputError(o.gripper, "max_opening", "the gripper closes on the part nowhere along the skeleton" + counts);
  }
  if (set.grid.paper_total > set.grid.total) {
    warnings.push_back(o.output + ": the paper's density (dtheta = dphi = delta_d / R, R " + std::to_string(set.grid.average_radius) +
                       " mm) gives " + std::to_string(set.grid.paper_total) + " samples, more than the budget of " +
                       std::to_string(grasp::kSampleBudget) + ": dtheta and dphi widened to " + std::to_string(set.grid.delta_theta) +
                       " rad (set --delta-theta and --delta-phi to choose)");
    if (!o.json) std::cerr << "pinch: warning: " << warnings.back() << "\n";
  }
}

void print_json(const Opts& o, const Generated& r, const std::vector<std::string>& warnings, const std::string& no_robust) {
  const auto& set = r.set;
  const auto& g = set.grid;
  const auto& times = r.times;
  nlohmann::json j{{"database", o.output}, {"samples", set.samples.size()}, {"positions", g.positions()}, {"n_theta", g.n_theta},
                   {"n_phi", g.n_phi}, {"average_radius_mm", g.average_radius}, {"delta_d_mm", g.delta_d},
                   {"delta_theta_rad", g.delta_theta}, {"delta_phi_rad", g.delta_phi}, {"feasible", set.feasible()},
                   {"with_contacts", set.count(core::GraspStatus::kContacts)},
                   {"stable_feasible", set.scores.count(core::GraspScores::kStable)},
                   {"robust", set.scores.count(core::GraspScores::kRobust)},
                   {"warnings", warnings}, {"no_robust", no_robust},
                   {"repair", nlohmann::json::parse(set.repair_json)}, {"seconds", r.seconds}, {"quality_seconds", r.quality_seconds},
                   {"phases_seconds", {{"collision", times.collision}, {"slicing", times.slicing}, {"contacts", times.contacts},
                                       {"quality", times.quality}, {"robustness", times.robustness}}},
                   {"epsilon_fallbacks", times.epsilon_fallbacks}, {"mass_kg", set.scores.mass},
                   {"robust_holding", holding_robust(set)}, {"peak_memory_mb", peak_memory_mb()},
                   {"paper", {{"samples", 26650}, {"feasible", 18041}, {"stable_feasible", 15378}, {"robust", 4284}}}};
  for (auto s : {core::GraspStatus::kContacts, core::GraspStatus::kCollision, core::GraspStatus::kTooWide,
                 core::GraspStatus::kEmpty, core::GraspStatus::kOneSided})
    j["status"][std::string(core::to_string(s))] = set.count(s);
  std::cout << j.dump(2) << "\n";
}

// Table II's counts beside the paper's
void print_counts(const core::GraspSet& set) {
  const std::size_t n = set.samples.size(), feasible = set.feasible(), with_contacts = set.count(core::GraspStatus::kContacts);
  const std::size_t stable = set.scores.count(core::GraspScores::kStable), robust = set.scores.count(core::GraspScores::kRobust);
  const double pct = 100.0 / static_cast<double>(n);
  std::printf("%-28s %8s %7s   %8s %7s\n", "", "ours", "%", "paper", "%");
  std::printf("%-28s %8zu %6.1f%%   %8d %6.1f%%\n", "feasible", feasible, feasible * pct, 18041, 67.7);
  std::printf("%-28s %8zu %6.1f%%\n", "  with contacts on both", with_contacts, with_contacts * pct);
  std::printf("%-28s %8zu %6.1f%%\n", "  nothing between fingers", set.count(core::GraspStatus::kEmpty),
              set.count(core::GraspStatus::kEmpty) * pct);
  std::printf("%-28s %8zu %6.1f%%\n", "  one side only", set.count(core::GraspStatus::kOneSided),
              set.count(core::GraspStatus::kOneSided) * pct);
  std::printf("%-28s %8zu %6.1f%%\n", "infeasible: collision", set.count(core::GraspStatus::kCollision),
              set.count(core::GraspStatus::kCollision) * pct);
  std::printf("%-28s %8zu %6.1f%%\n", "infeasible: wider than open", set.count(core::GraspStatus::kTooWide),
              set.count(core::GraspStatus::kTooWide) * pct);
  std::printf("%-28s %8zu %6.1f%%   %8d %6.1f%%\n", "stable and feasible (q > 0)", stable, stable * pct, 15378, 57.7);
  std::printf("%-28s %8zu %6.1f%%   %8d %6.1f%%\n", "robust", robust, robust * pct, 4284, 16.1);
}

void print_table(const Opts& o, const Inputs& in, const Generated& r, const std::string& no_robust) {
  const auto& set = r.set;
  const auto& g = set.grid;
  const auto& times = r.times;
  const auto& params = in.params;
  std::printf("part        %s (%zu triangles, %s)\n", in.part.file.c_str(), in.part.mesh.triangles.size(),
              in.part.report.closed ? "closed" : "open");
  std::printf("skeleton    %zu segments, %.1f mm in all\n", in.skeleton.segments.size(), in.skeleton.total_length());
  std::printf("R           %.3f mm%s -> dtheta %.4f rad, dphi %.4f rad\n", g.average_radius,
              std::isfinite(params.average_radius) ? " (given)" : " (mean surface distance to the skeleton)",
              g.delta_theta, g.delta_phi);
  std::printf("samples     %zu = sum(floor(L_i/dd)+1) * N_theta * N_phi = %zu * %d * %d   (paper: 26650 = 82 * 25 * 13)\n",
              set.samples.size(), g.positions(), g.n_theta, g.n_phi);
  print_counts(set);
  if (!no_robust.empty()) std::printf("            %s\n", no_robust.c_str());
  std::printf("contacts    %zu in all\n", set.contacts.size());
  std::printf("load        %.3f kg (%.0f kg/m3), F %.3g N per finger, mu %.3g, pad radius %.3g mm, lift %.3g m/s2: "
              "lambda >= 1 (holds) for %zu of %zu robust grasps, straight down\n",
              set.scores.mass, params.density, params.grip_force, params.mu, set.pad_radius, params.lift_acceleration,
              holding_robust(set), set.scores.count(core::GraspScores::kRobust));
  std::printf("time        %.2f s wall: sampling %.2f s wall, scoring %.2f s wall\n", r.seconds, r.seconds - r.quality_seconds,
              r.quality_seconds);
  std::printf("phases      collision %.3f s, slicing %.3f s, contacts %.3f s, quality (epsilon) %.3f s (summed over "
              "threads), robustness %.3f s; %zu of %zu epsilon sets fell back to qhull\n",
              times.collision, times.slicing, times.contacts, times.quality, times.robustness, times.epsilon_fallbacks,
              set.count(core::GraspStatus::kContacts));
  std::printf("memory      %.0f MB peak (resident)\n", peak_memory_mb());
  std::printf("wrote       %s\n", o.output.c_str());
}

void run_generate(const Opts& o) {
  Inputs in = read_inputs(o);
  if (!o.json)
    for (const auto& w : in.warnings) std::cerr << "pinch: warning: " << w << "\n";
  const Generated r = generate_and_score(o, in);
  check_result(o, in, r.set, in.warnings);
  const std::string no_robust = grasp::explain_no_robust(r.set, in.params.rho);
  if (!no_robust.empty()) in.warnings.push_back(o.output + ": " + no_robust);
  io::write_grasp_db(o.output, r.set);
  if (o.json)
    print_json(o, r, in.warnings, no_robust);
  else
    print_table(o, in, r, no_robust);
}
}  // namespace

void add_generate(CLI::App& app) {
  auto o = std::make_shared<Opts>();
  CLI::App* sub = app.add_subcommand("generate", "Sample grasps densely along a skeleton (paper Fig. 4) into a grasp database");
  o->sub = sub;
  sub->add_option("part", o->part, "part mesh")->required();
  sub->add_option("--skeleton,-s", o->skeleton, "skeleton JSON (S_p)")->required();
  sub->add_option("--gripper,-g", o->gripper, "gripper JSON")->required();
  sub->add_option("--params,-p", o->params, "parameters JSON (defaults: Table I)");
  sub->add_option("--output,-o", o->output, "grasp database to write (HDF5)")->required();
  add_part_args(sub, o->part_args);
  for (std::size_t k = 0; k < core::kRealParams.size(); ++k)
    sub->add_option(core::kRealParams[k].flag, o->flags[k], core::help_with_default(core::kRealParams[k]));
  sub->add_option("--quality", o->quality, "epsilon method: support (exact, fast; default) or qhull (full-hull reference)")
      ->check(CLI::IsMember({"support", "qhull"}));
  sub->add_option("--draws", o->draws, std::string(core::kDraws.help) + "; 0 to " + std::to_string(core::kDraws.hi));
  sub->add_option("--threads,-j", o->threads, "worker threads (0: all cores); results do not depend on it");
  sub->add_flag("--json", o->json, "machine-readable summary");
  sub->callback([o] { run_generate(*o); });
}

}  // namespace pinch::cli
