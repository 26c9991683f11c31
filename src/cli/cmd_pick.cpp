// pinch pick: simulates picking a pile's best option (or every free grasp of every option) in Bullet.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "pinch/bin_picking/pick.h"
#include "pinch/bin_picking/pick_param_table.h"
#include "pinch/bin_picking/pile.h"
#include "pinch/core/error.h"
#include "pinch/core/short_number.h"
#include "pinch/geom/part.h"
#include "pinch/io/atomic_file.h"
#include "pinch/io/grasp_selection_file.h"
#include "pinch/io/json_files.h"
#include "pinch/io/nominal_file.h"
#include "pinch/io/pile_file.h"
#include "grasp_sets.h"
#include "physics_flags.h"
#include "pick_frames.h"
#include "plan_flag.h"
#include "part_args.h"
#include "verbs.h"

namespace pinch::cli {

void add_pick(CLI::App& app) {
  struct Opts {
    std::string pile, skeleton, grasps, nominal, gripper, output, frames;
    PartArgs part_args;
    bin_picking::EvaluateOptions eval;
    std::unique_ptr<PhysicsFlags> physics;
    std::unique_ptr<PlanFlag> plan;
    bool all = false, json = false;
    int part = -1, grasp = -1;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* sub = app.add_subcommand("pick", "Simulate picks of a pile's best option in Bullet: approach, close, lift, hold (beyond the paper)");
  sub->add_option("pile", o->pile, "pile JSON from pinch pile")->required();
  sub->add_option("--skeleton,-s", o->skeleton, "the part's skeleton JSON (its convex pieces, as in pinch pile)")->required();
  sub->add_option("--grasps", o->grasps, "grasp set {G} from pinch select")->required();
  sub->add_option("--nominal", o->nominal, "also pick with the nominal grasps {N} of this file");
  sub->add_option("--gripper", o->gripper, "gripper JSON (default: the one the grasp set was made with)");
  sub->add_option("--candidates,-k", o->eval.candidates, "the last K parts added are candidates")->capture_default_str();
  sub->add_flag("--all", o->all, "pick with every free grasp of every candidate, each from the pile as it lies");
  o->plan = std::make_unique<PlanFlag>(sub);
  sub->add_option("--part", o->part, "pick this part of the pile (index in the pile file) with {G}'s first free grasp on it")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--grasp", o->grasp, "with --part: this grasp of {G} (index in the set, best first), free or not (the approach is still checked)")
      ->check(CLI::NonNegativeNumber);
  o->physics = std::make_unique<PhysicsFlags>(sub);
  add_part_args(sub, o->part_args);
  sub->add_option("--output,-o", o->output, "picks JSON to write");
  sub->add_option("--frames", o->frames, "also write each pick as PNG images (0.1 s apart, 960x540) into this folder: G_0_000.png, ...");
  sub->add_flag("--json", o->json, "machine-readable summary");
  sub->callback([o] {
    const bin_picking::PickSpec spec = o->physics->spec();
    const RatedPileInputs in = load_rated_pile_inputs(o->pile, o->grasps, o->gripper, o->part_args);
    const core::Pile& pile = in.pile;
    const io::GraspSelection& set = in.set;
    const core::GripperSpec& gripper = in.gripper;
    const geom::Part& part = in.part;
    const core::Skeleton skeleton = io::read_skeleton(o->skeleton);
    const bin_picking::PileModel model(part.solid(), skeleton, part.report.centre_of_mass);
    const collide::SceneCollider scene(part.mesh, pile.poses, gripper, pile.spec.walls);

    nlohmann::json picks = nlohmann::json::array();
    int tried = 0, succeeded = 0;
    if (o->grasp >= 0 && o->part < 0) throw core::InputError("", "--grasp", "needs --part");
    if (o->part >= static_cast<int>(pile.poses.size()))
      throw core::InputError(o->pile, "--part", "the pile has " + std::to_string(pile.poses.size()) + " parts");
    if (o->grasp >= static_cast<int>(set.grasps.size()))
      throw core::InputError(o->grasps, "--grasp", "the set has " + std::to_string(set.grasps.size()) + " grasps");
    auto pick_with = [&](const char* name, const std::vector<Eigen::Isometry3d>& grasps, const io::GraspSelection* scores) {
      bin_picking::PileRating rating = bin_picking::evaluate_pile(scene, pile, grasps, o->plan->apply(o->eval, part, gripper, spec, grasps));
      if (o->part >= 0) {
        // one part, as the user asked: its rating (or none), and the grasp given even if it is blocked
        bin_picking::CandidateRating c;
        c.part = o->part;
        for (const auto& r : rating.all)
          if (r.part == o->part) c = r;
        if (o->grasp >= 0 && scores) c.free_grasps = {o->grasp};  // a grasp of {G}; {N} takes its first free one
        rating.ranked.clear();
        if (!c.free_grasps.empty()) rating.ranked.push_back(c);
      }
      for (const auto& option : rating.ranked) {
        for (int g : option.best_first()) {
          const Eigen::Isometry3d world_T_gripper = pile.poses[option.part] * grasps[g];
          const int every = o->frames.empty() ? 0 : static_cast<int>(std::lround(0.1 / spec.time_step));
          const bin_picking::PickResult r = bin_picking::simulate_pick(model, pile, option.part, world_T_gripper, gripper, spec, every);
          if (!o->frames.empty())
            write_pick_frames(o->frames, std::string(name) + "_" + std::to_string(tried), part, pile, option.part, gripper, r, 960, 540);
          nlohmann::json p{{"set", name}, {"part", option.part}, {"grasp", g}, {"outcome", bin_picking::name(r.outcome)},
                           {"lifted_mm", r.lifted}, {"hold_slip_mm", r.hold_slip}, {"hold_rotation_deg", r.hold_rotation},
                           {"grip_width_mm", r.grip_width}, {"mass_kg", r.mass}};
          if (scores) p["q"] = scores->grasps[g].q, p["r"] = scores->grasps[g].r, p["Q"] = scores->grasps[g].Q;
          if (r.outcome == bin_picking::PickOutcome::kCollidedOnApproach) p["blocker"] = r.blocker.kind == collide::Blocker::Kind::kPart ? nlohmann::json(r.blocker.part) : nlohmann::json(collide::name(r.blocker.kind));
          if (r.outcome == bin_picking::PickOutcome::kDraggedNeighbour) p["neighbour"] = r.neighbour_lifted;
          picks.push_back(p);
          ++tried;
          succeeded += r.outcome == bin_picking::PickOutcome::kSuccess;
          if (!o->json)
            std::printf("pick        %s: part %d with grasp %d: %s (lifted %.1f mm, moved %.2f mm and %.2f deg against the fingers)\n",
                        name, option.part, g, std::string(bin_picking::name(r.outcome)).c_str(), r.lifted, r.hold_slip, r.hold_rotation);
          if (!o->all) return;
        }
      }
      if (rating.ranked.empty() && !o->json) std::printf("pick        %s: no valid picking option in this pile\n", name);
    };
    pick_with("G", poses_of(set), &set);
    if (!o->nominal.empty()) pick_with("N", poses_of(io::read_nominal_grasps(o->nominal)), nullptr);

    const nlohmann::json out{{"format", "pinch-picks"}, {"version", 1}, {"units", "mm"},
                             {"frame", "world: z up, ground plane z = 0"}, {"pile", o->pile}, {"grasps", o->grasps},
                             {"nominal", o->nominal}, {"skeleton", o->skeleton}, {"candidates", o->eval.candidates},
                             {"plan", o->plan->describe()},
                             {"part_asked", o->part}, {"grasp_asked", o->grasp},
                             {"all", o->all}, {"gripper", nlohmann::json::parse(io::gripper_to_json(gripper))},
                             {"physics", bin_picking::pick_spec_json(spec)}, {"picks", picks}};
    if (!o->output.empty()) io::write_file_atomically(o->output, out.dump(1) + "\n");
    if (o->json) {
      std::cout << nlohmann::json{{"picks", tried}, {"succeeded", succeeded}, {"output", o->output}}.dump(2) << "\n";
      return;
    }
    std::printf("picks       %d tried, %d succeeded\n", tried, succeeded);
    if (!o->output.empty()) std::printf("wrote       %s\n", o->output.c_str());
  });
}

}  // namespace pinch::cli
