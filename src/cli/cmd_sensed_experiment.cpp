// pinch sensed-experiment: over many piles and each noise model, what rating and picking from a depth camera's
// pose estimates costs against the true poses.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

#include "pinch/core/pile_params.h"
#include "pinch/bin_picking/pile.h"
#include "pinch/core/error.h"
#include "pinch/core/atomic_file.h"
#include "pinch/io/json_files.h"
#include "pinch/sensing/sensed_experiment.h"
#include "grasp_sets.h"
#include "part_args.h"
#include "progress.h"
#include "sensing_args.h"
#include "verbs.h"

namespace pinch::cli {

namespace {

nlohmann::json row_json(const sensing::SensedNoiseResult& r) {
  auto num = [](double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); };
  const sensing::DepthConditioning c = sensing::conditioning_for(r.noise);
  return {{"noise", sensing::name(r.noise)},
          {"conditioning", {{"floor_scale", c.floor_scale}, {"smoothing_radius_px", c.smoothing_radius_px},
                            {"smoothing_range_mm", c.smoothing_range_mm}, {"floor_margin_mm", c.floor_margin_mm}}},
          {"pose_error", {{"translation_mm", {{"median", num(sensing::quantile(r.translation_mm, 0.5))}, {"p90", num(sensing::quantile(r.translation_mm, 0.9))}}},
                          {"rotation_deg", {{"median", num(sensing::quantile(r.rotation_deg, 0.5))}, {"p90", num(sensing::quantile(r.rotation_deg, 0.9))}}}}},
          {"visible", r.visible}, {"found", r.found}, {"recall", r.recall()}, {"false_estimates", r.false_estimates},
          {"kendall_tau", {{"median", num(sensing::quantile(r.kendall_tau, 0.5))}, {"piles", r.kendall_tau.size()}}},
          {"best_option_held", {{"true_poses", r.true_held}, {"sensed", r.sensed_held}, {"true_only", r.true_only},
                                {"sensed_only", r.sensed_only}, {"mcnemar_p", r.mcnemar_p}}}};
}

std::string table(const sensing::SensedExperimentResult& res) {
  std::ostringstream t;
  t << "| noise | pose error median (p90) | recall | Kendall τ median | best option held: true → sensed (McNemar p) |\n"
       "|---|---|---|---|---|\n";
  char line[512];
  for (const auto& r : res.rows) {
    std::snprintf(line, sizeof line, "| %s | %.2f mm, %.2f° (%.2f mm, %.2f°) | %.3f | %.3f | %d → %d of %d (p = %.3g) |\n",
                  std::string(sensing::name(r.noise)).c_str(), sensing::quantile(r.translation_mm, 0.5), sensing::quantile(r.rotation_deg, 0.5),
                  sensing::quantile(r.translation_mm, 0.9), sensing::quantile(r.rotation_deg, 0.9), r.recall(),
                  sensing::quantile(r.kendall_tau, 0.5), r.true_held, r.sensed_held, res.piles, r.mcnemar_p);
    t << line;
  }
  return t.str();
}

}  // namespace

void add_sensed_experiment(CLI::App& app) {
  struct Opts {
    std::string part, skeleton, grasps, gripper, out, noises = "none,dexnet,nguyen,dropout";
    PartArgs part_args;
    SensingArgs sensing;
    sensing::SensedExperimentSpec spec;
    bool no_picks = false;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* sub = app.add_subcommand("sensed-experiment", "Many piles rated and picked from a depth camera's estimates, against the true poses");
  sub->add_option("part", o->part, "part mesh")->required();
  sub->add_option("--skeleton,-s", o->skeleton, "skeleton JSON (the pile's convex pieces)")->required();
  sub->add_option("--grasps", o->grasps, "grasp set {G} from pinch select")->required();
  sub->add_option("--gripper", o->gripper, "gripper JSON (default: the grasp set's)");
  sub->add_option("--camera", o->sensing.camera, "depth camera JSON (pinch-camera)")->required();
  sub->add_option("--noise-models", o->noises, "comma-separated: none, dexnet, nguyen, dropout")->capture_default_str();
  sub->add_option("--piles", o->spec.piles, "piles")->check(CLI::Range(1, 100000))->capture_default_str();
  sub->add_option("--count,-n", o->spec.pile.count, "parts per pile")->check(CLI::Range(core::kPileCount.lo, core::kPileCount.hi))->capture_default_str();
  sub->add_option("--seed", o->spec.pile.seed, "seed of the first pile; pile i uses seed + i (and so does its noise)")->capture_default_str();
  sub->add_option("--candidates,-k", o->spec.evaluate.candidates, "candidates per pile")->capture_default_str();
  sub->add_flag("--bin", o->spec.pile.walls.present, "piles in a bin with walls");
  sub->add_flag("--no-picks", o->no_picks, "rate only: no Bullet picks");
  sub->add_option("-o,--output", o->out, "results JSON");
  add_part_args(sub, o->part_args);
  sub->callback([o] {
    o->spec.noises.clear();
    std::stringstream list(o->noises);
    for (std::string n; std::getline(list, n, ',');) {
      try {
        o->spec.noises.push_back(sensing::noise_model(n));
      } catch (const std::invalid_argument& e) {
        throw core::InputError("--noise-models", "", e.what());
      }
    }
    o->spec.picks = !o->no_picks;
    const io::GraspSelection set = io::read_grasp_selection(o->grasps);
    const core::GripperSpec gripper = gripper_of(set, o->grasps, o->gripper);
    const geom::Part part = o->part_args.load_online(o->part, gripper.max_opening);
    const core::Skeleton skeleton = io::read_skeleton(o->skeleton);
    core::Pile empty;
    empty.spec = o->spec.pile;
    const sensing::DepthCamera camera = o->sensing.read_camera(empty);
    const bin_picking::PartPileModels models(part, skeleton);
    sensing::Sensor sensor(camera, part.mesh);
    const auto t0 = std::chrono::steady_clock::now();
    const auto res = sensing::run_sensed_experiment(models, sensor, poses_of(set), gripper, o->spec, [](int done, int total) {
      std::fprintf(stderr, "\rsensed-experiment: pile %d of %d", done, total);
      if (done == total) std::fprintf(stderr, "\n");
    });
    nlohmann::json rows = nlohmann::json::array();
    for (const auto& r : res.rows) rows.push_back(row_json(r));
    const nlohmann::json j{{"format", "pinch-sensed-experiment"}, {"version", 1}, {"part", o->part}, {"grasps", o->grasps},
                           {"camera", {{"file", o->sensing.camera}, {"model", camera.model}}}, {"piles", res.piles},
                           {"count", o->spec.pile.count}, {"seed", o->spec.pile.seed}, {"candidates", o->spec.evaluate.candidates},
                           {"picks", o->spec.picks}, {"parameters", sensing_parameters_json(o->sensing)}, {"rows", rows}};
    if (!o->out.empty()) core::write_file_atomically(o->out, j.dump(1) + "\n");
    std::cout << table(res);
    std::printf("%d piles of %d parts in %.0f s\n", res.piles, o->spec.pile.count, seconds_since(t0));
  });
}

}  // namespace pinch::cli
