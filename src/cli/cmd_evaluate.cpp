// pinch evaluate: rates the candidates of a pile by their collision-free grasps ({G}, and {N} if given).
#include <chrono>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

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
#include "grasp_sets.h"
#include "part_args.h"
#include "progress.h"
#include "sensing_args.h"
#include "verbs.h"

namespace pinch::cli {

namespace {

// --sensed: the pile as the camera sees it, rated on the estimates; the true pile only scores the result
void evaluate_sensed(const std::string& pile_path, const std::string& grasps, const std::string& gripper_file,
                     const PartArgs& part_args, const SensingArgs& args, const bin_picking::EvaluateOptions& eo, bool json) {
  const RatedPileInputs in = load_rated_pile_inputs(pile_path, grasps, gripper_file, part_args);
  const sensing::DepthCamera camera = args.read_camera(in.pile);
  const auto t0 = std::chrono::steady_clock::now();
  sensing::Sensor sensor(camera, in.part.mesh);
  const sensing::SensedPile s = sensor.sense(in.pile, args.options());
  const sensing::SensedRating r = sensing::rate_sensed(in.part.mesh, s, in.pile, in.gripper, poses_of(in.set), eo);
  const double seconds = seconds_since(t0);
  std::vector<std::string> names;
  for (std::size_t i = 0; i < in.set.grasps.size(); ++i) names.push_back("G" + std::to_string(i));
  nlohmann::json j{{"pile", pile_path}, {"candidates", eo.candidates},
                   {"sensed", sensed_json(s, args, camera)},
                   {"generated", {{"grasps", in.set.grasps.size()}, {"valid_options", r.sensed.valid_options()},
                                  {"ranking", rating_json(r.sensed, names)}, {"blocked", blame_json(r.sensed)},
                                  {"against_truth", sensed_rating_json(r)}, {"seconds", seconds}}}};
  if (json) {
    std::cout << j.dump(2) << "\n";
    return;
  }
  if (const std::string none = no_part_visible(s); !none.empty()) std::printf("%s\n", none.c_str());
  std::printf("pile %s seen by %s (noise %s): %d of %zu parts visible, %zu estimated, recall %.2f\n", pile_path.c_str(),
              camera.model.c_str(), args.noise.c_str(), s.visible(), in.pile.poses.size(), s.estimated.poses.size(), s.recall());
  std::printf("{G} %zu grasps on the estimates: %d valid picking options (%.2f s in all); blocked: %s\n", in.set.grasps.size(),
              r.sensed.valid_options(), seconds, blame_json(r.sensed).dump().c_str());
  std::printf("  Kendall tau against the true poses' rating: %.3f over %d candidates\n", r.kendall_tau, r.compared);
  for (std::size_t k = 0; k < r.sensed.ranked.size(); ++k) {
    const int t = s.truth_of[r.sensed.ranked[k].part];
    std::printf("  #%zu estimated part %2d (true part %2d)  %3zu free  best G%d\n", k + 1, r.sensed.ranked[k].part, t,
                r.sensed.ranked[k].free_grasps.size(), r.sensed.ranked[k].best);
  }
  if (r.best_estimate >= 0)
    std::printf("  the first option's gripper in the true pile: %s\n", collide::describe(r.best_in_truth).c_str());
}

}  // namespace

void add_evaluate(CLI::App& app) {
  struct Opts {
    std::string pile, grasps, nominal, gripper;
    PartArgs part_args;
    SensingArgs sensing;
    bin_picking::EvaluateOptions eval;
    bool json = false;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* sub = app.add_subcommand("evaluate", "Rate a pile's candidates by their collision-free grasps (paper §III)");
  sub->add_option("pile", o->pile, "pile JSON")->required();
  sub->add_option("--grasps", o->grasps, "grasp set JSON from pinch select")->required();
  sub->add_option("--nominal", o->nominal, "also rate the nominal grasps {N} of this file");
  sub->add_option("--gripper", o->gripper, "gripper JSON (default: the one the grasp set was made with)");
  sub->add_option("--candidates,-k", o->eval.candidates, "the last K parts added are candidates")->capture_default_str();
  sub->add_option("--lift-check", o->eval.lift_check, "mm; > 0 also eliminates pinned candidates (lifted up to this far, every 5 mm, they hit a neighbour that lowering them 5 mm does not)");
  sub->add_option("--approach-path", o->eval.approach_path, "mm; > 0 also checks the gripper every 5 mm back along its approach");
  sub->add_option("--reach-cone", o->eval.reach_cone_deg, "deg; > 0 rejects approaches further than this from straight down");
  sub->add_flag("--closing-check", o->eval.closing_check, "also eliminates grasps with another part between the open fingers, where they close");
  add_part_args(sub, o->part_args);
  add_sensing_args(sub, o->sensing);
  sub->add_flag("--json", o->json, "machine-readable output");
  sub->callback([o] {
    if (o->sensing.on()) return evaluate_sensed(o->pile, o->grasps, o->gripper, o->part_args, o->sensing, o->eval, o->json);
    const RatedPileInputs in = load_rated_pile_inputs(o->pile, o->grasps, o->gripper, o->part_args);
    const core::Pile& pile = in.pile;
    const io::GraspSelection& set = in.set;
    const core::GripperSpec& gripper = in.gripper;
    const geom::Part& part = in.part;
    const collide::SceneCollider scene(part.mesh, pile.poses, gripper, pile.spec.walls);
    const bin_picking::EvaluateOptions& eo = o->eval;
    const auto t0 = std::chrono::steady_clock::now();
    const bin_picking::PileRating rg = bin_picking::evaluate_pile(scene, pile, poses_of(set), eo);
    const double tg = seconds_since(t0);
    std::vector<std::string> gnames;
    for (std::size_t i = 0; i < set.grasps.size(); ++i) gnames.push_back("G" + std::to_string(i));
    nlohmann::json j{{"pile", o->pile}, {"candidates", eo.candidates}, {"generated", {{"grasps", set.grasps.size()},
                     {"valid_options", rg.valid_options()}, {"ranking", rating_json(rg, gnames)}, {"blocked", blame_json(rg)},
                     {"seconds", tg}}}};
    std::vector<io::NominalGraspEntry> nominal;
    bin_picking::PileRating rn;
    if (!o->nominal.empty()) {
      nominal = io::read_nominal_grasps(o->nominal);
      rn = bin_picking::evaluate_pile(scene, pile, poses_of(nominal), eo);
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

}  // namespace pinch::cli
