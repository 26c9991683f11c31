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
#include "pinch/core/atomic_file.h"
#include "pinch/io/grasp_selection_file.h"
#include "pinch/io/json_files.h"
#include "pinch/io/nominal_file.h"
#include "pinch/io/pile_file.h"
#include "grasp_sets.h"
#include "physics_flags.h"
#include "pick_frames.h"
#include "plan_flag.h"
#include "part_args.h"
#include "sensing_args.h"
#include "verbs.h"

namespace pinch::cli {

namespace {
struct Opts {
  std::string pile, skeleton, grasps, nominal, gripper, output, frames;
  PartArgs part_args;
  SensingArgs sensing;
  bin_picking::EvaluateOptions eval;
  std::unique_ptr<PhysicsFlags> physics;
  std::unique_ptr<PlanFlag> plan;
  bool all = false, json = false;
  int part = -1, grasp = -1;
};

// the pile, its part and the simulation's settings, and the picks made so far
struct Picker {
  const Opts& o;
  const bin_picking::PickSpec spec;
  const RatedPileInputs in;
  const core::Skeleton skeleton;
  const bin_picking::PartPileModels models;  // the scene shares the solid's BVH when the solid is the surface
  const collide::SceneCollider scene;
  nlohmann::json picks = nlohmann::json::array();
  int tried = 0, succeeded = 0;

  explicit Picker(const Opts& opts)
      : o(opts), spec(o.physics->spec()), in(load_rated_pile_inputs(o.pile, o.grasps, o.gripper, o.part_args)),
        skeleton(io::read_skeleton(o.skeleton)), models(announce_pile_model(in.part), skeleton),
        scene(models.surface(), in.pile.poses, in.gripper, in.pile.spec.walls) {
    if (o.grasp >= 0 && o.part < 0) throw core::InputError("", "--grasp", "needs --part");
    if (o.part >= static_cast<int>(in.pile.poses.size()))
      throw core::InputError(o.pile, "--part", "the pile has " + std::to_string(in.pile.poses.size()) + " parts");
    if (o.grasp >= static_cast<int>(in.set.grasps.size()))
      throw core::InputError(o.grasps, "--grasp", "the set has " + std::to_string(in.set.grasps.size()) + " grasps");
  }

  // the pile's options, best first; with --part, that part alone, and the grasp given even if it is blocked
  std::vector<bin_picking::CandidateRating> options(const std::vector<Eigen::Isometry3d>& grasps, bool of_set) const {
    bin_picking::PileRating rating =
        bin_picking::evaluate_pile(scene, in.pile, grasps, o.plan->apply(o.eval, in.part, in.gripper, spec, grasps));
    if (o.part < 0) return rating.ranked;
    bin_picking::CandidateRating c;
    c.part = o.part;
    for (const auto& r : rating.all)
      if (r.part == o.part) c = r;
    if (o.grasp >= 0 && of_set) c.free_grasps = {o.grasp};  // a grasp of {G}; {N} takes its first free one
    if (c.free_grasps.empty()) return {};
    return {c};
  }

  void pick(const char* name, const bin_picking::CandidateRating& option, int g, const std::vector<Eigen::Isometry3d>& grasps,
            const io::GraspSelection* scores) {
    const Eigen::Isometry3d part_T_gripper = option.part_T_gripper(g, grasps);
    pick_at(name, option.part, g, in.pile.poses[option.part] * part_T_gripper, scores, option.is_turned(g) ? &part_T_gripper : nullptr,
            option.is_raised(g));
  }

  // the gripper at a world pose (planned on the true pose, or on an estimate of it) picking true part `part`; `turned`:
  // the grasp moved from its sampled pose (turned toward straight down, or `raised` off the ground), as T_part_gripper
  void pick_at(const char* name, int part, int g, const Eigen::Isometry3d& world_T_gripper, const io::GraspSelection* scores,
               const Eigen::Isometry3d* turned = nullptr, bool raised = false) {
    const int every = o.frames.empty() ? 0 : static_cast<int>(std::lround(0.1 / spec.time_step));
    const bin_picking::PickResult r = bin_picking::simulate_pick(models.model, in.pile, part, world_T_gripper, in.gripper, spec, every);
    if (!o.frames.empty())
      write_pick_frames(o.frames, std::string(name) + "_" + std::to_string(tried), in.part, in.pile, part, in.gripper, r, 960, 540);
    nlohmann::json p{{"set", name}, {"part", part}, {"grasp", g}, {"outcome", bin_picking::name(r.outcome)},
                     {"lifted_mm", r.lifted}, {"hold_slip_mm", r.hold_slip}, {"hold_rotation_deg", r.hold_rotation},
                     {"grip_width_mm", r.grip_width}, {"mass_kg", r.mass}};
    if (scores) p["q"] = scores->grasps[g].q, p["r"] = scores->grasps[g].r, p["Q"] = scores->grasps[g].Q;
    p["turned"] = turned != nullptr && !raised;
    if (raised) p["raised"] = true;  // only when raised: the files of picks that were not stay as they were
    p["approach_tilt_deg"] = std::acos(std::clamp(-world_T_gripper.linear()(2, 2), -1.0, 1.0)) * 180.0 / M_PI;  // from straight down
    std::string load;  // planned for hold: λ for the part as it lies, and the limit that binds
    if (const bin_picking::GraspLoads* loads = o.plan->loads()) {
      const Eigen::Matrix3d& R = in.pile.poses[part].linear();
      const grasp::LoadResistance l = turned ? loads->in_pile(loads->line_at(*turned), R) : loads->in_pile(g, R);
      p["lambda_pile"] = l.lambda, p["binding_limit"] = grasp::name(l.binding);
      char text[64];
      std::snprintf(text, sizeof text, ", lambda %.2f (%s)", l.lambda, std::string(grasp::name(l.binding)).c_str());
      load = text;
    }
    if (r.outcome == bin_picking::PickOutcome::kCollidedOnApproach)
      p["blocker"] = r.blocker.kind == collide::Blocker::Kind::kPart ? nlohmann::json(r.blocker.part)
                                                                     : nlohmann::json(collide::name(r.blocker.kind));
    if (r.outcome == bin_picking::PickOutcome::kDraggedNeighbour) p["neighbour"] = r.neighbour_lifted;
    picks.push_back(p);
    ++tried;
    succeeded += r.outcome == bin_picking::PickOutcome::kSuccess;
    if (!o.json)
      std::printf("pick        %s: part %d with grasp %d%s: %s (lifted %.1f mm, moved %.2f mm and %.2f deg against the fingers%s)\n",
                  name, part, g, turned ? " turned toward straight down" : "", std::string(bin_picking::name(r.outcome)).c_str(), r.lifted, r.hold_slip, r.hold_rotation,
                  load.c_str());
  }

  // the best option's best grasp, or with --all every free grasp of every option
  void pick_with(const char* name, const std::vector<Eigen::Isometry3d>& grasps, const io::GraspSelection* scores) {
    const auto ranked = options(grasps, scores != nullptr);
    for (const auto& option : ranked)
      for (int g : option.best_first()) {
        pick(name, option, g, grasps, scores);
        if (!o.all) return;
      }
    if (ranked.empty() && !o.json) std::printf("pick        %s: no valid picking option in this pile\n", name);
  }
};

// --sensed: the first option rated on the camera's estimates, its grasp planned on the estimate and executed in the
// true pile, on the true part the estimate names (or, for a false estimate, the true part nearest the gripper)
nlohmann::json pick_sensed(Picker& picker, const Opts& o) {
  const sensing::DepthCamera camera = o.sensing.read_camera(picker.in.pile);
  sensing::Sensor sensor(camera, picker.in.part.mesh);
  const sensing::SensedPile s = sensor.sense(picker.in.pile, o.sensing.options());
  const auto grasps = poses_of(picker.in.set);
  const sensing::SensedRating r = sensing::rate_sensed(picker.in.part.mesh, s, picker.in.pile, picker.in.gripper, grasps, o.eval);
  nlohmann::json j = sensed_rating_json(r);
  j["visible"] = s.visible(), j["found"] = s.found();
  if (r.best_estimate < 0) {
    const std::string none = no_part_visible(s);
    if (!o.json) std::printf("pick        G: %s\n", none.empty() ? "no valid picking option on the estimates" : none.c_str());
    return j;
  }
  const int part = sensing::true_part_of(s, r.best_estimate, picker.in.pile, r.best_gripper);
  if (r.best_true_part >= 0) {
    const auto& e = s.truth[r.best_true_part].error;
    j["pose_error"] = {{"translation_mm", e.translation_mm}, {"rotation_deg", e.rotation_deg}};
    if (!o.json) std::printf("sensed      estimated part %d is true part %d, off by %.2f mm and %.2f deg\n", r.best_estimate, part,
                             e.translation_mm, e.rotation_deg);
  }
  picker.pick_at("G", part, r.sensed.ranked.front().best, r.best_gripper, &picker.in.set);
  return j;
}

void run_pick(const Opts& o) {
  Picker picker(o);
  nlohmann::json sensed;
  if (o.sensing.on()) sensed = pick_sensed(picker, o);
  else picker.pick_with("G", poses_of(picker.in.set), &picker.in.set);
  if (!o.nominal.empty()) picker.pick_with("N", poses_of(io::read_nominal_grasps(o.nominal)), nullptr);
  nlohmann::json out{{"format", "pinch-picks"}, {"version", 1}, {"units", "mm"},
                           {"frame", "world: z up, ground plane z = 0"}, {"pile", o.pile}, {"grasps", o.grasps},
                           {"nominal", o.nominal}, {"skeleton", o.skeleton}, {"candidates", o.eval.candidates},
                           {"plan", o.plan->describe()},
                           {"part_asked", o.part}, {"grasp_asked", o.grasp},
                           {"all", o.all}, {"gripper", nlohmann::json::parse(io::gripper_to_json(picker.in.gripper))},
                           {"physics", bin_picking::pick_spec_json(picker.spec)}, {"picks", picker.picks}};
  if (o.sensing.on()) out["sensed"] = sensed, out["sensed"]["camera"] = o.sensing.camera, out["sensed"]["noise"] = o.sensing.noise;
  if (!o.output.empty()) core::write_file_atomically(o.output, out.dump(1) + "\n");
  if (o.json) {
    std::cout << nlohmann::json{{"picks", picker.tried}, {"succeeded", picker.succeeded}, {"output", o.output}}.dump(2) << "\n";
    return;
  }
  std::printf("picks       %d tried, %d succeeded\n", picker.tried, picker.succeeded);
  if (!o.output.empty()) std::printf("wrote       %s\n", o.output.c_str());
}
}  // namespace

void add_pick(CLI::App& app) {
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
  add_sensing_args(sub, o->sensing);
  sub->callback([o] { run_pick(*o); });
}

}  // namespace pinch::cli
