// pinch experiment: the paper's many-pile experiment, {G} against {N} with a paired t-test.
#include <chrono>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "pinch/core/pile_params.h"
#include "pinch/bin_picking/experiment.h"
#include "pinch/bin_picking/pile.h"
#include "pinch/core/error.h"
#include "pinch/geom/part.h"
#include "pinch/grasp/single_grasp.h"
#include "pinch/core/atomic_file.h"
#include "pinch/io/grasp_selection_file.h"
#include "pinch/io/json_files.h"
#include "pinch/io/nominal_file.h"
#include "pinch/io/pile_file.h"
#include "experiment_picks.h"
#include "grasp_sets.h"
#include "physics_flags.h"
#include "part_args.h"
#include "progress.h"
#include "verbs.h"

namespace pinch::cli {

namespace {
struct Opts {
  std::string part, skeleton, grasps, nominal, gripper, csv, params;
  PartArgs part_args;
  bin_picking::ExperimentSpec spec;
  bool json = false, no_penetration = false, picks = false;
  PickExperimentArgs pick;
  std::unique_ptr<PhysicsFlags> physics;
};

void add_pile_options(CLI::App* sub, Opts& o) {
  sub->add_option("part", o.part, "part mesh")->required();
  sub->add_option("--skeleton,-s", o.skeleton, "skeleton JSON")->required();
  sub->add_option("--grasps", o.grasps, "grasp set {G} from pinch select")->required();
  sub->add_option("--nominal", o.nominal, "nominal grasps {N}")->required();
  sub->add_option("--gripper", o.gripper, "gripper JSON (default: the grasp set's)");
  sub->add_option("--params,-p", o.params, "parameters JSON, for the q of the nominal grasps (defaults: Table I)");
  sub->add_option("--piles", o.spec.piles, "piles")->check(CLI::Range(2, 100000))->capture_default_str();
  sub->add_option("--count,-n", o.spec.pile.count, "parts per pile")->check(CLI::Range(core::kPileCount.lo, core::kPileCount.hi))->capture_default_str();
  sub->add_option("--candidates,-k", o.spec.evaluate.candidates, "candidates per pile")->capture_default_str();
  sub->add_option("--seed", o.spec.pile.seed, "seed of the first pile; pile i uses seed + i")->capture_default_str();
  sub->add_flag("--bin", o.spec.pile.walls.present, "piles in a bin with walls");
  sub->add_option("--lift-check", o.spec.evaluate.lift_check, "mm; > 0 eliminates pinned candidates (beyond the paper)");
  sub->add_option("--approach-path", o.spec.evaluate.approach_path, "mm; > 0 checks the approach path too (beyond the paper)");
  sub->add_option("--reach-cone", o.spec.evaluate.reach_cone_deg, "deg; > 0 limits approach directions (beyond the paper)");
  sub->add_flag("--no-penetration", o.no_penetration, "skip measuring interpenetration on the true meshes");
  sub->add_option("--threads,-j", o.spec.threads, "parallel piles (0: all cores); results do not depend on it");
  sub->add_option("--csv", o.csv, "per-pile CSV to write");
}

void add_pick_options(CLI::App* sub, Opts& o) {
  sub->add_flag("--picks", o.picks, "also pick in Bullet: best options, every {G} option, the prediction set's grasps, cleared bins, "
                "each check's column (--lift-check, --approach-path and --reach-cone then set theirs, default 5 mm, 100 mm, 60 deg; the closing check is on; beyond the paper)");
  sub->add_option("--picks-per-pile", o.pick.spec.picks_per_pile, "--picks: prediction-set grasps picked per pile")
      ->check(CLI::Range(0, 10000))->capture_default_str();
  sub->add_option("--clear-piles", o.pick.spec.clear_piles, "--picks: the first this many piles are also cleared with {G} and {N}")
      ->check(CLI::Range(0, 100000))->capture_default_str();
  sub->add_option("--max-failures", o.pick.spec.max_failures_in_a_row, "--picks: clearing stops after this many failed picks in a row")
      ->check(CLI::Range(1, 1000))->capture_default_str();
  sub->add_option("--predict-grasps", o.pick.predict_path, "--picks: the set whose q, r and Q are tested against pick success (default {G})");
  sub->add_flag("--rank-by-load", o.pick.spec.rank_by_load,
               "--picks: each option's best grasp is its free grasp with the largest lambda as the part lies");
  sub->add_flag("--plan-for-hold", o.pick.spec.plan_for_hold,
               "--picks: options ranked by the lambda of their best free grasp as the part lies (as --rank-by-load), "
               "the lift check and the reach cone applied to them (beyond the paper)");
  sub->add_option("--trials-csv", o.pick.trials_csv, "--picks: CSV of the prediction set's picks");
}

// {N} through the same contact and quality code as {G}, so their q is known
nlohmann::json nominal_qualities(const geom::Part& part, const core::GripperSpec& gripper, const core::Params& params,
                                 const std::vector<io::NominalGraspEntry>& nominal) {
  nlohmann::json nominal_q = nlohmann::json::array();
  for (const auto& n : nominal) {
    const auto e = grasp::evaluate_grasp(part, gripper, params, n.pose());
    nominal_q.push_back({{"name", n.name}, {"status", core::to_string(e.status)}, {"q", e.quality.q},
                         {"q_reason", grasp::to_string(e.quality.reason)}, {"contacts", e.contacts.size()}});
  }
  return nominal_q;
}

// --picks: the pick experiment, each check in its own column
void run_picks(Opts& o, const io::GraspSelection& set, const core::GripperSpec& gripper, const geom::Part& part,
               const core::Skeleton& skel, const std::vector<io::NominalGraspEntry>& nominal, const core::Params& params) {
  PickExperimentArgs& a = o.pick;
  a.spec.pick = o.physics->spec();
  a.spec.both_engines = o.physics->both();
  a.spec.epsilon = params.epsilon;
  a.spec.piles = o.spec;
  const double settings[] = {o.spec.evaluate.lift_check, o.spec.evaluate.approach_path, o.spec.evaluate.reach_cone_deg};
  for (int c = 0; c < 3; ++c)
    if (settings[c] > 0.0) a.spec.checks[c] = settings[c];
  a.spec.piles.evaluate = bin_picking::EvaluateOptions{};  // the paper's; each check gets its own column
  a.spec.piles.evaluate.candidates = o.spec.evaluate.candidates;
  a.grasps_path = o.grasps, a.nominal_path = o.nominal, a.csv = o.csv, a.json = o.json;
  if (a.predict_path.empty()) a.predict_path = o.grasps;
  const io::GraspSelection predict = a.predict_path == o.grasps ? set : io::read_grasp_selection(a.predict_path);
  run_pick_experiment_verb(part, skel, gripper, set, nominal, predict, a);
}

void write_experiment_csv(const Opts& o, const geom::Part& part, std::size_t grasps, std::size_t nominals,
                          const bin_picking::ExperimentResult& r) {
  std::ostringstream s;
  s << "# pinch experiment: part " << part.file << " (sha256 " << part.sha256 << "), grasps " << o.grasps << " ("
    << grasps << "), nominal " << o.nominal << " (" << nominals << "), parts " << o.spec.pile.count
    << ", candidates " << o.spec.evaluate.candidates << ", lift_check " << o.spec.evaluate.lift_check << " mm, approach_path "
    << o.spec.evaluate.approach_path << " mm, reach_cone " << o.spec.evaluate.reach_cone_deg << " deg\n";
  s << "pile,seed,valid_generated,valid_nominal,max_penetration_mm,touching_pairs\n";
  for (std::size_t i = 0; i < r.piles.size(); ++i)
    s << i << ',' << r.piles[i].seed << ',' << r.piles[i].valid_generated << ',' << r.piles[i].valid_nominal << ','
      << r.piles[i].max_penetration << ',' << r.piles[i].touching_pairs << '\n';
  core::write_file_atomically(o.csv, s.str());
}

// the paper's experiment: valid picking options per pile, {G} against {N}
void run_paper_experiment(const Opts& o, const io::GraspSelection& set, const core::GripperSpec& gripper, const geom::Part& part,
                          const core::Skeleton& skel, const std::vector<io::NominalGraspEntry>& nominal,
                          const nlohmann::json& nominal_q) {
  Progress bar("experiment", "piles", !o.json);
  const auto t0 = std::chrono::steady_clock::now();
  const bin_picking::ExperimentResult r = bin_picking::run_experiment(part, skel, gripper, poses_of(set),
                                                      poses_of(nominal), o.spec,
                                                      [&bar](std::size_t d, std::size_t t) { bar.update(d, t); });
  const double secs = seconds_since(t0);
  bar.finish();
  double worst = 0.0;
  for (const auto& p : r.piles) worst = std::max(worst, p.max_penetration);
  if (!o.csv.empty()) write_experiment_csv(o, part, set.grasps.size(), nominal.size(), r);
  const auto& t = r.test;
  if (o.json) {
    std::cout << nlohmann::json{{"piles", r.piles.size()}, {"parts", o.spec.pile.count}, {"candidates", o.spec.evaluate.candidates},
                                {"generated", {{"grasps", set.grasps.size()}, {"mean", t.mean_a}, {"sd", t.sd_a}}},
                                {"nominal", {{"grasps", nominal.size()}, {"mean", t.mean_b}, {"sd", t.sd_b}, {"q", nominal_q}}},
                                {"t", t.t}, {"df", t.df}, {"p_two_sided", t.p_two_sided}, {"max_penetration_mm", worst},
                                {"seconds", secs}, {"paper", {{"generated_mean", 8}, {"nominal_mean", 5}, {"p", 7.55e-25}}}}
                     .dump(2) << "\n";
    return;
  }
  std::printf("experiment  %zu piles x %d parts, candidates = last %d, seeds %u..%u, %.1f s\n", r.piles.size(),
              o.spec.pile.count, o.spec.evaluate.candidates, o.spec.pile.seed,
              o.spec.pile.seed + static_cast<unsigned>(r.piles.size()) - 1, secs);
  std::printf("nominal q   ");
  for (const auto& n : nominal_q) std::printf("%s %.4f  ", n["name"].get<std::string>().c_str(), n["q"].get<double>());
  std::printf("\n%-34s %10s %10s\n", "valid picking options per pile", "ours", "paper");
  std::printf("%-34s %6.2f ± %-5.2f %6d\n", ("{G} (" + std::to_string(set.grasps.size()) + " grasps)").c_str(), t.mean_a, t.sd_a, 8);
  std::printf("%-34s %6.2f ± %-5.2f %6d\n", ("{N} (" + std::to_string(nominal.size()) + " grasps)").c_str(), t.mean_b, t.sd_b, 5);
  std::printf("paired t-test: t = %.3f, df = %d, two-sided p = %.3g   (paper: p = 7.55e-25)\n", t.t, t.df, t.p_two_sided);
  std::printf("deepest interpenetration over all piles: %.2f mm\n", worst);
}

void run_experiment_verb(Opts& o) {
  const io::GraspSelection set = io::read_grasp_selection(o.grasps);
  const core::GripperSpec gripper = gripper_of(set, o.grasps, o.gripper);
  const geom::Part part = o.part_args.load_online(o.part, gripper.max_opening);
  const core::Skeleton skel = io::read_skeleton(o.skeleton);
  const auto nominal = io::read_nominal_grasps(o.nominal);
  const core::Params params = o.params.empty() ? core::Params{} : io::read_params(o.params);
  const nlohmann::json nominal_q = nominal_qualities(part, gripper, params, nominal);
  o.spec.measure_penetration = !o.no_penetration;
  if (o.picks)
    run_picks(o, set, gripper, part, skel, nominal, params);
  else
    run_paper_experiment(o, set, gripper, part, skel, nominal, nominal_q);
}
}  // namespace

void add_experiment(CLI::App& app) {
  auto o = std::make_shared<Opts>();
  CLI::App* sub = app.add_subcommand("experiment", "The paper's experiment: P piles, {G} against {N}, paired t-test (Tables III-IV)");
  add_pile_options(sub, *o);
  add_pick_options(sub, *o);
  o->physics = std::make_unique<PhysicsFlags>(sub, true);
  add_part_args(sub, o->part_args);
  sub->add_flag("--json", o->json, "machine-readable output");
  sub->callback([o] { run_experiment_verb(*o); });
}

}  // namespace pinch::cli
