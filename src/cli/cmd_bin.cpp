// pinch pile / evaluate / experiment: the online stage (paper §III-IV) from the command line.
#include <chrono>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "pinch/bin/experiment.h"
#include "pinch/bin/pile.h"
#include "pinch/core/error.h"
#include "pinch/geom/part.h"
#include "pinch/grasp/single_grasp.h"
#include "pinch/io/atomic_file.h"
#include "pinch/io/grasp_selection_file.h"
#include "pinch/io/json_files.h"
#include "pinch/io/nominal_file.h"
#include "pinch/io/pile_file.h"
#include "progress.h"
#include "part_args.h"
#include "verbs.h"

namespace pinch::cli {

namespace {
double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::vector<Eigen::Isometry3d> poses_of(const io::GraspSelection& s) {
  std::vector<Eigen::Isometry3d> out;
  for (const auto& g : s.grasps) out.push_back(g.pose);
  return out;
}

std::vector<Eigen::Isometry3d> poses_of(const std::vector<io::NominalGraspEntry>& n) {
  std::vector<Eigen::Isometry3d> out;
  for (const auto& g : n) out.push_back(g.pose());
  return out;
}

core::GripperSpec gripper_of(const io::GraspSelection& s, const std::string& path, const std::string& override_path) {
  if (!override_path.empty()) return io::read_gripper(override_path);
  if (s.gripper_json.empty() || s.gripper_json == "{}") throw core::InputError(path, "gripper", "missing: pass --gripper");
  return io::parse_gripper(s.gripper_json, path + " (gripper)");
}

// why the grasps of every candidate were blocked, summed over the candidates (the blame for each rejection)
nlohmann::json blame_json(const bin::PileRating& r) {
  std::size_t free = 0, ground = 0, wall = 0, unreachable = 0, parts = 0;
  for (const auto& c : r.all)
    for (int b : c.blocked_by) {
      if (b == collide::kFree) ++free;
      else if (b == collide::kGround) ++ground;
      else if (b == collide::kWall) ++wall;
      else if (b == bin::kUnreachable) ++unreachable;
      else ++parts;
    }
  return {{"free", free}, {"ground", ground}, {"wall", wall}, {"unreachable", unreachable}, {"other_parts", parts}};
}

nlohmann::json rating_json(const bin::PileRating& r, const std::vector<std::string>& names) {
  nlohmann::json list = nlohmann::json::array();
  for (std::size_t k = 0; k < r.ranked.size(); ++k) {
    const auto& c = r.ranked[k];
    list.push_back({{"rank", k + 1}, {"part", c.part}, {"free_grasps", c.free_grasps.size()}, {"best_grasp", c.best},
                    {"best_name", c.best >= 0 && c.best < static_cast<int>(names.size()) ? names[c.best] : ""},
                    {"free", c.free_grasps}});
  }
  return list;
}
}  // namespace

void add_pile(CLI::App& app) {
  struct Opts { std::string part, skeleton, output; PartArgs part_args; core::PileSpec spec; bool json = false; };
  auto o = std::make_shared<Opts>();
  CLI::App* sub = app.add_subcommand("pile", "Simulate a random pile with Bullet (parts dropped one at a time) and write it");
  sub->add_option("part", o->part, "part mesh")->required();
  sub->add_option("--skeleton,-s", o->skeleton, "skeleton JSON (also splits the part into convex pieces)")->required();
  sub->add_option("--count,-n", o->spec.count, "parts")->check(CLI::Range(1, 500))->capture_default_str();
  sub->add_option("--seed", o->spec.seed, "random seed")->capture_default_str();
  sub->add_flag("--bin", o->spec.walls.present, "drop into a bin with walls (half width and height below)");
  sub->add_option("--bin-half-width", o->spec.walls.half_width, "mm")->capture_default_str();
  sub->add_option("--bin-height", o->spec.walls.height, "mm")->capture_default_str();
  add_part_args(sub, o->part_args);
  sub->add_option("--output,-o", o->output, "pile JSON to write")->required();
  sub->add_flag("--json", o->json, "machine-readable summary");
  sub->callback([o] {
    const geom::Part part = o->part_args.load(o->part);
    const core::Skeleton skel = io::read_skeleton(o->skeleton);
    const auto t0 = std::chrono::steady_clock::now();
    const bin::PileModel model(part.solid(), skel, part.report.centre_of_mass);
    core::Pile pile = bin::simulate_pile(model, o->spec);
    const double sim = seconds_since(t0);
    bin::measure_penetration(model, pile);
    pile.part_file = part.file;
    pile.part_sha256 = part.sha256;
    io::write_pile(o->output, pile);
    if (o->json) {
      std::cout << nlohmann::json{{"parts", pile.poses.size()}, {"seed", o->spec.seed}, {"simulation_seconds", sim},
                                  {"max_penetration_mm", pile.max_penetration}, {"touching_pairs", pile.touching_pairs}, {"redrops", pile.redrops},
                                  {"output", o->output}}.dump(2) << "\n";
      return;
    }
    std::printf("pile        %zu parts, seed %u, simulated in %.2f s\n", pile.poses.size(), o->spec.seed, sim);
    std::printf("contact     %d touching pairs; deepest interpenetration %.2f mm (true meshes); %d drops redone\n",
                pile.touching_pairs, pile.max_penetration, pile.redrops);
    std::printf("wrote       %s\n", o->output.c_str());
  });
}

void add_evaluate(CLI::App& app) {
  struct Opts {
    std::string pile, grasps, nominal, gripper;
    PartArgs part_args;
    bin::EvaluateOptions eval;
    bool json = false;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* sub = app.add_subcommand("evaluate", "Rate a pile's candidates by their collision-free grasps (paper §III)");
  sub->add_option("pile", o->pile, "pile JSON")->required();
  sub->add_option("--grasps", o->grasps, "grasp set JSON from pinch select")->required();
  sub->add_option("--nominal", o->nominal, "also rate the nominal grasps {N} of this file");
  sub->add_option("--gripper", o->gripper, "gripper JSON (default: the one the grasp set was made with)");
  sub->add_option("--candidates,-k", o->eval.candidates, "the last K parts added are candidates")->capture_default_str();
  sub->add_option("--lift-check", o->eval.lift_check, "mm; > 0 also eliminates pinned candidates (lifted this far, they hit a neighbour)");
  sub->add_option("--approach-path", o->eval.approach_path, "mm; > 0 also checks the gripper every 5 mm back along its approach");
  sub->add_option("--reach-cone", o->eval.reach_cone_deg, "deg; > 0 rejects approaches further than this from straight down");
  add_part_args(sub, o->part_args);
  sub->add_flag("--json", o->json, "machine-readable output");
  sub->callback([o] {
    const core::Pile pile = io::read_pile(o->pile);
    const io::GraspSelection set = io::read_grasp_selection(o->grasps);
    const core::GripperSpec gripper = gripper_of(set, o->grasps, o->gripper);
    const geom::Part part = o->part_args.load(pile.part_file, gripper.max_opening);
    if (!pile.part_sha256.empty() && pile.part_sha256 != part.sha256)
      throw core::InputError(o->pile, "part.sha256", "the part file changed since the pile was made");
    const collide::SceneCollider scene(part.mesh, pile.poses, gripper, pile.spec.walls);
    const bin::EvaluateOptions& eo = o->eval;
    const auto t0 = std::chrono::steady_clock::now();
    const bin::PileRating rg = bin::evaluate_pile(scene, pile, poses_of(set), eo);
    const double tg = seconds_since(t0);
    std::vector<std::string> gnames;
    for (std::size_t i = 0; i < set.grasps.size(); ++i) gnames.push_back("G" + std::to_string(i));
    nlohmann::json j{{"pile", o->pile}, {"candidates", eo.candidates}, {"generated", {{"grasps", set.grasps.size()},
                     {"valid_options", rg.valid_options()}, {"ranking", rating_json(rg, gnames)}, {"blocked", blame_json(rg)},
                     {"seconds", tg}}}};
    std::vector<io::NominalGraspEntry> nominal;
    bin::PileRating rn;
    if (!o->nominal.empty()) {
      nominal = io::read_nominal_grasps(o->nominal);
      rn = bin::evaluate_pile(scene, pile, poses_of(nominal), eo);
      std::vector<std::string> names;
      for (const auto& n : nominal) names.push_back(n.name);
      j["nominal"] = {{"grasps", nominal.size()}, {"valid_options", rn.valid_options()}, {"ranking", rating_json(rn, names)},
                      {"blocked", blame_json(rn)}};
    }
    if (o->json) {
      std::cout << j.dump(2) << "\n";
      return;
    }
    std::printf("pile %s: %zu parts, candidates = the last %d\n", o->pile.c_str(), pile.poses.size(), eo.candidates);
    std::printf("{G} %zu grasps: %d valid picking options (%.2f ms); blocked: %s\n", set.grasps.size(), rg.valid_options(),
                1e3 * tg, blame_json(rg).dump().c_str());
    for (std::size_t k = 0; k < rg.ranked.size(); ++k)
      std::printf("  #%zu part %2d  %3zu free  best G%d (Q %.3f)\n", k + 1, rg.ranked[k].part, rg.ranked[k].free_grasps.size(),
                  rg.ranked[k].best, set.grasps[rg.ranked[k].best].Q);
    if (!o->nominal.empty()) {
      std::printf("{N} %zu grasps: %d valid picking options; blocked: %s\n", nominal.size(), rn.valid_options(),
                  blame_json(rn).dump().c_str());
      for (std::size_t k = 0; k < rn.ranked.size(); ++k)
        std::printf("  #%zu part %2d  %3zu free  best %s\n", k + 1, rn.ranked[k].part, rn.ranked[k].free_grasps.size(),
                    nominal[rn.ranked[k].best].name.c_str());
    }
  });
}

void add_experiment(CLI::App& app) {
  struct Opts {
    std::string part, skeleton, grasps, nominal, gripper, csv, params;
    PartArgs part_args;
    bin::ExperimentSpec spec;
    bool json = false, no_penetration = false;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* sub = app.add_subcommand("experiment", "The paper's experiment: P piles, {G} against {N}, paired t-test (Tables III-IV)");
  sub->add_option("part", o->part, "part mesh")->required();
  sub->add_option("--skeleton,-s", o->skeleton, "skeleton JSON")->required();
  sub->add_option("--grasps", o->grasps, "grasp set {G} from pinch select")->required();
  sub->add_option("--nominal", o->nominal, "nominal grasps {N}")->required();
  sub->add_option("--gripper", o->gripper, "gripper JSON (default: the grasp set's)");
  sub->add_option("--params,-p", o->params, "parameters JSON, for the q of the nominal grasps (defaults: Table I)");
  sub->add_option("--piles", o->spec.piles, "piles")->check(CLI::Range(2, 100000))->capture_default_str();
  sub->add_option("--count,-n", o->spec.pile.count, "parts per pile")->check(CLI::Range(1, 500))->capture_default_str();
  sub->add_option("--candidates,-k", o->spec.evaluate.candidates, "candidates per pile")->capture_default_str();
  sub->add_option("--seed", o->spec.pile.seed, "seed of the first pile; pile i uses seed + i")->capture_default_str();
  sub->add_flag("--bin", o->spec.pile.walls.present, "piles in a bin with walls");
  sub->add_option("--lift-check", o->spec.evaluate.lift_check, "mm; > 0 eliminates pinned candidates (beyond the paper)");
  sub->add_option("--approach-path", o->spec.evaluate.approach_path, "mm; > 0 checks the approach path too (beyond the paper)");
  sub->add_option("--reach-cone", o->spec.evaluate.reach_cone_deg, "deg; > 0 limits approach directions (beyond the paper)");
  sub->add_flag("--no-penetration", o->no_penetration, "skip measuring interpenetration on the true meshes");
  sub->add_option("--threads,-j", o->spec.threads, "parallel piles (0: all cores); results do not depend on it");
  sub->add_option("--csv", o->csv, "per-pile CSV to write");
  add_part_args(sub, o->part_args);
  sub->add_flag("--json", o->json, "machine-readable output");
  sub->callback([o] {
    const io::GraspSelection set = io::read_grasp_selection(o->grasps);
    const core::GripperSpec gripper = gripper_of(set, o->grasps, o->gripper);
    const geom::Part part = o->part_args.load(o->part, gripper.max_opening);
    const core::Skeleton skel = io::read_skeleton(o->skeleton);
    const auto nominal = io::read_nominal_grasps(o->nominal);
    const core::Params params = o->params.empty() ? core::Params{} : io::read_params(o->params);
    // {N} through the same contact and quality code as {G}, so their q is known
    nlohmann::json nominal_q = nlohmann::json::array();
    for (const auto& n : nominal) {
      const auto e = grasp::evaluate_grasp(part, gripper, params, n.pose());
      nominal_q.push_back({{"name", n.name}, {"status", core::to_string(e.status)}, {"q", e.quality.q},
                           {"q_reason", grasp::to_string(e.quality.reason)}, {"contacts", e.contacts.size()}});
    }
    o->spec.measure_penetration = !o->no_penetration;
    Progress bar("experiment", "piles", !o->json);
    const auto t0 = std::chrono::steady_clock::now();
    const bin::ExperimentResult r = bin::run_experiment(part, skel, gripper, poses_of(set),
                                                        poses_of(nominal), o->spec,
                                                        [&bar](std::size_t d, std::size_t t) { bar.update(d, t); });
    const double secs = seconds_since(t0);
    bar.finish();
    double worst = 0.0;
    for (const auto& p : r.piles) worst = std::max(worst, p.max_penetration);
    if (!o->csv.empty()) {
      std::ostringstream s;
      s << "# pinch experiment: part " << part.file << " (sha256 " << part.sha256 << "), grasps " << o->grasps << " ("
        << set.grasps.size() << "), nominal " << o->nominal << " (" << nominal.size() << "), parts " << o->spec.pile.count
        << ", candidates " << o->spec.evaluate.candidates << ", lift_check " << o->spec.evaluate.lift_check << " mm, approach_path "
        << o->spec.evaluate.approach_path << " mm, reach_cone " << o->spec.evaluate.reach_cone_deg << " deg\n";
      s << "pile,seed,valid_generated,valid_nominal,max_penetration_mm,touching_pairs\n";
      for (std::size_t i = 0; i < r.piles.size(); ++i)
        s << i << ',' << r.piles[i].seed << ',' << r.piles[i].valid_generated << ',' << r.piles[i].valid_nominal << ','
          << r.piles[i].max_penetration << ',' << r.piles[i].touching_pairs << '\n';
      io::write_file_atomically(o->csv, s.str());
    }
    const auto& t = r.test;
    if (o->json) {
      std::cout << nlohmann::json{{"piles", r.piles.size()}, {"parts", o->spec.pile.count}, {"candidates", o->spec.evaluate.candidates},
                                  {"generated", {{"grasps", set.grasps.size()}, {"mean", t.mean_a}, {"sd", t.sd_a}}},
                                  {"nominal", {{"grasps", nominal.size()}, {"mean", t.mean_b}, {"sd", t.sd_b}, {"q", nominal_q}}},
                                  {"t", t.t}, {"df", t.df}, {"p_two_sided", t.p_two_sided}, {"max_penetration_mm", worst},
                                  {"seconds", secs}, {"paper", {{"generated_mean", 8}, {"nominal_mean", 5}, {"p", 7.55e-25}}}}
                       .dump(2) << "\n";
      return;
    }
    std::printf("experiment  %zu piles x %d parts, candidates = last %d, seeds %u..%u, %.1f s\n", r.piles.size(),
                o->spec.pile.count, o->spec.evaluate.candidates, o->spec.pile.seed,
                o->spec.pile.seed + static_cast<unsigned>(r.piles.size()) - 1, secs);
    std::printf("nominal q   ");
    for (const auto& n : nominal_q) std::printf("%s %.4f  ", n["name"].get<std::string>().c_str(), n["q"].get<double>());
    std::printf("\n%-34s %10s %10s\n", "valid picking options per pile", "ours", "paper");
    std::printf("%-34s %6.2f ± %-5.2f %6d\n", ("{G} (" + std::to_string(set.grasps.size()) + " grasps)").c_str(), t.mean_a, t.sd_a, 8);
    std::printf("%-34s %6.2f ± %-5.2f %6d\n", ("{N} (" + std::to_string(nominal.size()) + " grasps)").c_str(), t.mean_b, t.sd_b, 5);
    std::printf("paired t-test: t = %.3f, df = %d, two-sided p = %.3g   (paper: p = 7.55e-25)\n", t.t, t.df, t.p_two_sided);
    std::printf("deepest interpenetration over all piles: %.2f mm\n", worst);
  });
}

}  // namespace pinch::cli
