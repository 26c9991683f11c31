// pinch clear: picks a pile's best option again and again, the pile settling after each pick, until the bin is empty.
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "pinch/bin_picking/clear.h"
#include "pinch/bin_picking/pick_param_table.h"
#include "pinch/bin_picking/pile.h"
#include "pinch/core/atomic_file.h"
#include "pinch/io/json_files.h"
#include "pinch/io/pile_file.h"
#include "pinch/io/grasp_selection_file.h"
#include "grasp_sets.h"
#include "part_args.h"
#include "physics_flags.h"
#include "plan_flag.h"
#include "sensing_args.h"
#include "verbs.h"

namespace pinch::cli {

namespace {
nlohmann::json clear_json(const bin_picking::ClearResult& r) {
  nlohmann::json outcomes, attempts = nlohmann::json::array();
  for (std::size_t k = 0; k < r.outcomes.size(); ++k) outcomes[std::string(bin_picking::kPickOutcomeNames[k])] = r.outcomes[k];
  for (const auto& a : r.attempts) {
    attempts.push_back({{"part", a.part}, {"grasp", a.grasp}, {"parts_left", a.left}, {"outcome", bin_picking::name(a.outcome)},
                        {"pinned", a.pinned}, {"turned", a.turned}});
    if (a.lambda >= 0.0) attempts.back()["lambda"] = a.lambda;
    if (a.raised) attempts.back()["raised"] = true;  // only when raised: the files of picks that were not stay as they were
  }
  return {{"parts", r.parts}, {"cleared", r.cleared}, {"cleared_share", r.cleared_share()}, {"stop", bin_picking::name(r.stop)},
          {"outcomes", outcomes}, {"attempts", attempts}};
}

// The bin as the clearing left it, a pile of its own (its parts in their order of addition, their interpenetration
// measured again); an emptied bin is no pile and writes no file.
void write_left(const std::string& path, const core::Pile& pile, const bin_picking::ClearResult& r,
                const bin_picking::PileModel& model) {
  if (r.left.empty()) return;
  core::Pile left = pile;
  left.poses = r.left;
  left.spec.count = static_cast<int>(r.left.size());
  bin_picking::measure_penetration(model, left);
  io::write_pile(path, left);
}

}  // namespace

void add_clear(CLI::App& app) {
  struct Opts {
    std::string pile, skeleton, grasps, nominal, gripper, output, left;
    PartArgs part_args;
    SensingArgs sensing;
    bin_picking::ClearSpec spec;
    std::unique_ptr<PhysicsFlags> physics;
    std::unique_ptr<PlanFlag> plan;
    bool json = false;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* sub = app.add_subcommand("clear", "Clear a pile: pick the best option, let the pile settle, again until empty or stuck (beyond the paper)");
  sub->add_option("pile", o->pile, "pile JSON from pinch pile")->required();
  sub->add_option("--skeleton,-s", o->skeleton, "the part's skeleton JSON (its convex pieces, as in pinch pile)")->required();
  sub->add_option("--grasps", o->grasps, "grasp set {G} from pinch select")->required();
  sub->add_option("--nominal", o->nominal, "also clear the same pile with the nominal grasps {N} of this file");
  sub->add_option("--gripper", o->gripper, "gripper JSON (default: the one the grasp set was made with)");
  sub->add_option("--candidates,-k", o->spec.evaluate.candidates, "the last K parts still in the bin are candidates")->capture_default_str();
  sub->add_option("--max-failures", o->spec.max_failures_in_a_row, "stop after this many failed picks in a row")
      ->check(CLI::Range(1, 1000))->capture_default_str();
  sub->add_option("--max-attempts", o->spec.max_attempts, "stop after this many picks (0: twice the parts)")
      ->check(CLI::Range(0, 100000))->capture_default_str();
  o->plan = std::make_unique<PlanFlag>(sub);
  o->physics = std::make_unique<PhysicsFlags>(sub);
  add_part_args(sub, o->part_args);
  add_sensing_args(sub, o->sensing);
  sub->add_option("--output,-o", o->output, "clearing JSON to write");
  sub->add_option("--left", o->left, "pile JSON to write: the parts {G}'s clearing left in the bin, as they lie");
  sub->add_flag("--json", o->json, "machine-readable summary");
  sub->callback([o] {
    o->spec.pick = o->physics->spec();
    const RatedPileInputs in = load_rated_pile_inputs(o->pile, o->grasps, o->gripper, o->part_args);
    const core::Skeleton skeleton = io::read_skeleton(o->skeleton);
    const bin_picking::PartPileModels models(announce_pile_model(in.part), skeleton);
    std::unique_ptr<sensing::Sensor> sensor;  // --sensed: every pick planned on what the camera sees of the bin
    if (o->sensing.on()) sensor = std::make_unique<sensing::Sensor>(o->sensing.read_camera(in.pile), in.part.mesh);
    const sensing::SensingOptions sensing = o->sensing.on() ? o->sensing.options() : sensing::SensingOptions{};
    nlohmann::json sets;
    std::size_t left_parts = 0;  // in the --left pile; none: not written
    auto clear_with = [&](const char* name, const std::vector<Eigen::Isometry3d>& grasps) {
      bin_picking::ClearSpec spec = o->spec;
      spec.evaluate = o->plan->apply(spec.evaluate, in.part, in.gripper, spec.pick, grasps);
      const bin_picking::ClearResult r =
          sensor ? bin_picking::clear_bin(models.model, models.surface(), in.pile, grasps, in.gripper, spec,
                                          sensing::sensed_planner(*sensor, in.gripper, grasps, spec.evaluate, sensing))
                 : bin_picking::clear_bin(models.model, models.surface(), in.pile, grasps, in.gripper, spec);
      sets[name] = clear_json(r);
      if (name == std::string("G") && !o->left.empty()) write_left(o->left, in.pile, r, models.model), left_parts = r.left.size();
      if (o->json) return;
      std::printf("clear       %s: %d of %d parts (%.0f %%) in %zu picks, stopped: %s\n", name, r.cleared, r.parts,
                  100.0 * r.cleared_share(), r.attempts.size(), std::string(bin_picking::name(r.stop)).c_str());
      std::printf("            failures:");
      int failures = 0;
      for (std::size_t k = 1; k < r.outcomes.size(); ++k)
        if (r.outcomes[k]) std::printf(" %s %d", std::string(bin_picking::kPickOutcomeNames[k]).c_str(), r.outcomes[k]), failures += r.outcomes[k];
      std::printf("%s\n", failures ? "" : " none");
    };
    clear_with("G", poses_of(in.set));
    if (!o->nominal.empty()) clear_with("N", poses_of(io::read_nominal_grasps(o->nominal)));
    nlohmann::json out{{"format", "pinch-clear"}, {"version", 1}, {"units", "mm"},
                             {"frame", "world: z up, ground plane z = 0"}, {"pile", o->pile}, {"grasps", o->grasps},
                             {"nominal", o->nominal}, {"skeleton", o->skeleton}, {"candidates", o->spec.evaluate.candidates},
                             {"plan", o->plan->describe()},
                             {"max_failures_in_a_row", o->spec.max_failures_in_a_row}, {"max_attempts", o->spec.max_attempts},
                             {"gripper", nlohmann::json::parse(io::gripper_to_json(in.gripper))},
                             {"physics", bin_picking::pick_spec_json(o->spec.pick)}, {"sets", sets}};
    if (o->sensing.on()) out["sensed"] = {{"camera", o->sensing.camera}, {"noise", o->sensing.noise}, {"seed", o->sensing.seed}};
    if (!o->output.empty()) core::write_file_atomically(o->output, out.dump(1) + "\n");
    if (o->json) {
      std::cout << nlohmann::json{{"sets", sets}, {"output", o->output}, {"left", left_parts ? o->left : ""}}.dump(2) << "\n";
      return;
    }
    if (!o->output.empty()) std::printf("wrote       %s\n", o->output.c_str());
    if (left_parts) std::printf("wrote       %s (the %zu parts left)\n", o->left.c_str(), left_parts);
    else if (!o->left.empty()) std::printf("left        the bin is empty: %s not written\n", o->left.c_str());
  });
}

}  // namespace pinch::cli
