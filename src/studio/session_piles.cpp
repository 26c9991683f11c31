// The session's piles: a pile simulated and rated on a job, its best option picked in Bullet or MuJoCo and played
// back, and the pile seen by a depth camera.
#include "session.h"

#include <cmath>
#include <cstdio>
#include <optional>

#include "pinch/bin_picking/pile.h"
#include "pinch/collide/scene_collider.h"
#include "pinch/grasp/select.h"
#include "pinch/io/grasp_selection_file.h"
#include "pinch/bin_picking/evaluate.h"
#include "pinch/bin_picking/grasp_loads.h"
#include "pinch/sensing/pose_estimation.h"
#include "pinch/sensing/sensed_figures.h"

namespace pinch::studio {

namespace {
constexpr double kFrameSpacing = 1.0 / 30.0;  // s of the pick's clock between recorded frames
}

void Session::make_pile(unsigned seed) {
  if (!doc.data.part || !doc.data.database || !doc.data.database->scores.present())
    return status.error("a pile needs a part and a generated grasp set");
  if (doc.editor.skeleton().segments.empty()) return status.error("a pile needs the skeleton (its convex pieces)");
  pile_seed = seed;
  io::GraspSelection top = plan_for_hold ? hold_pool() : io::make_selection(*doc.data.database, grasp::top_by_quality(*doc.data.database, 10.0), "", "top 10% by Q");
  status.info("simulating pile " + std::to_string(seed));
  pile_job_.start([part = *doc.data.part, skel = doc.editor.skeleton(), gripper = doc.gripper, nominal = doc.nominal,
                   top = std::move(top), seed, candidates = scene.candidates, planned = plan_for_hold,
                   mu = doc.params.mu](JobControl& control) mutable {
    control.stage = "simulating the pile";
    core::PileSpec spec;
    spec.seed = seed;
    PileResult r;
    r.pile = bin_picking::simulate_pile(part.solid(), skel, part.report.centre_of_mass, spec);
    r.pile.part_file = part.file;
    control.progress = 0.8, control.stage = "rating its candidates";
    // the pool's symmetric images here, off the UI thread: finding the part's symmetries takes up to half a second
    if (planned) core::close_under_symmetries(top, sensing::part_symmetries(part.mesh));
    const collide::SceneCollider scene(part.mesh, r.pile.poses, gripper, r.pile.spec.walls);
    std::vector<Eigen::Isometry3d> g, n;
    for (const auto& x : top.grasps) g.push_back(x.pose);
    for (const auto& x : nominal) n.push_back(x.pose());
    bin_picking::EvaluateOptions eo;
    eo.candidates = candidates;
    // planned as pinch clear --plan-for-hold plans, with the pads' μ the studio's pick uses
    std::optional<bin_picking::GraspLoads> loads;
    if (planned) {
      bin_picking::PickSpec spec;
      spec.mu = mu;
      loads = bin_picking::make_grasp_loads(part, gripper, core::Params{}.epsilon, spec, g);
      eo = bin_picking::planned_for_hold(eo, &*loads);
    }
    const bin_picking::PileRating rated = bin_picking::evaluate_pile(scene, r.pile, g, eo);
    r.valid_g = rated.valid_options();
    r.valid_n = n.empty() ? 0 : bin_picking::evaluate_pile(scene, r.pile, n).valid_options();
    r.g = g.size();
    r.n = n.size();
    r.shown = bin_picking::shown_options(rated, r.pile, g);  // the view shows this rating, not another
    if (!rated.ranked.empty()) {
      r.best_part = rated.ranked[0].part;
      r.best_grasp = r.pile.poses[r.best_part] * rated.ranked[0].part_T_gripper(rated.ranked[0].best, g);
    }
    r.top = std::move(top);
    return r;
  });
}

// the pool the planner for hold picks from, as the quick start selects it: every robust grasp (--top 100%); the
// pile's job closes it under the part's symmetries (--symmetric)
io::GraspSelection Session::hold_pool() const {
  return io::make_selection(*doc.data.database, grasp::top_by_quality(*doc.data.database, 100.0), "", "every robust grasp by Q");
}

void Session::wait_for_pile() {
  pile_job_.wait();
  poll_pile();
}

void Session::poll_pile() {
  if (!pile_job_.ready()) return;  // polled every frame: its messages are made only once it is done
  collect(pile_job_, "pile", "pile " + std::to_string(pile_seed) + " cancelled", [this](PileResult r) {
    pile_ = std::move(r);
    pick_.reset();  // a pick belongs to the pile it was made in
    pick_playing = false;
    fit(render::ViewDirection::kIso, pile_->pile.poses);  // frame the whole pile
    status.info("pile " + std::to_string(pile_seed) + (plan_for_hold ? " planned for hold" : "") + ": {G} " + std::to_string(pile_->valid_g) + " valid picking options (" +
                std::to_string(pile_->g) + " grasps), {N} " + std::to_string(pile_->valid_n) + " (" + std::to_string(pile_->n) + " grasps)");
    show_pile = true;
  });
}

void Session::pick_best() {
  if (!pile_ || pile_->best_part < 0) return status.error("a pick needs a pile with a valid picking option");
  if (pick_job_.running()) return;
  status.info("picking part " + std::to_string(pile_->best_part) + " in " + std::string(bin_picking::name(pick_engine)));
  pick_job_.start([part = *doc.data.part, skel = doc.editor.skeleton(), gripper = doc.gripper, pile = pile_->pile,
                   at = pile_->best_part, grasp = pile_->best_grasp, mu = doc.params.mu,
                   engine = pick_engine](JobControl& control) {
    control.stage = "building the part's convex pieces";
    const bin_picking::PileModel model(part.solid(), skel, part.report.centre_of_mass);
    control.progress = 0.2, control.stage = "approach, close, lift, hold";
    PickPlayback p;
    p.part = at;
    p.spec.mu = mu;  // the pads' friction is q's: the parameter panel's μ
    p.spec.engine = engine;
    const int every = std::max(1, static_cast<int>(std::lround(kFrameSpacing / p.spec.time_step)));
    p.result = bin_picking::simulate_pick(model, pile, at, grasp, gripper, p.spec, every, true);
    return p;
  });
}

void Session::wait_for_pick() {
  pick_job_.wait();
  poll_pick();
}

void Session::poll_pick() {
  collect(pick_job_, "pick", "pick cancelled", [this](PickPlayback p) {
    pick_ = std::move(p);
    show_pile = true;
    pick_playing = true;
    show_pick_at(pick_->result.frames.empty() ? 0.0 : pick_->result.frames.front().time);
    status.info("pick: " + pick_summary());
  });
}

void Session::show_pick_at(double time) {
  if (!pick_ || pick_->result.frames.empty()) return;
  const auto& frames = pick_->result.frames;
  std::size_t k = 0;
  while (k + 1 < frames.size() && frames[k + 1].time <= time + 1e-9) ++k;
  pick_time_ = time;
  if (k != pick_frame_) touch();
  pick_frame_ = k;
}

void Session::advance_pick(double seconds) {
  if (!pick_playing || !pick_ || pick_->result.frames.empty()) return;
  show_pick_at(pick_time_ + seconds);
  if (pick_frame_ + 1 >= pick_->result.frames.size()) pick_playing = false;
}

std::string Session::pick_summary() const {
  if (!pick_) return "";
  const bin_picking::PickResult& r = pick_->result;
  const bin_picking::PickSpec& s = pick_->spec;
  char why[200];
  switch (r.outcome) {
    case bin_picking::PickOutcome::kSuccess:
    case bin_picking::PickOutcome::kSlipped:
    case bin_picking::PickOutcome::kRotatedOut:
      std::snprintf(why, sizeof why, "lifted %.0f mm; moved %.1f mm and %.1f deg against the fingers (tolerance %.0f mm, %.0f deg)",
                    r.lifted, r.hold_slip, r.hold_rotation, s.hold_slip, s.hold_rotation);
      break;
    case bin_picking::PickOutcome::kCollidedOnApproach:
      std::snprintf(why, sizeof why, "the open gripper hit %s on its way in",
                    collide::describe(r.blocker).c_str());
      break;
    case bin_picking::PickOutcome::kMissed: std::snprintf(why, sizeof why, "the fingers closed to %.1f mm without both pads on the part", r.grip_width); break;
    case bin_picking::PickOutcome::kDraggedNeighbour: std::snprintf(why, sizeof why, "part %d came up with it", r.neighbour_lifted); break;
    case bin_picking::PickOutcome::kPinned: std::snprintf(why, sizeof why, "a neighbour lying on it kept it down (lifted %.0f mm)", r.lifted); break;
  }
  return "part " + std::to_string(pick_->part) + " " + std::string(bin_picking::name(r.outcome)) + ": " + why;
}

void Session::sense_pile(const std::string& camera_file, sensing::NoiseModel noise) {
  if (!pile_ || !doc.data.part) return status.error("sensing needs a pile");
  if (sense_job_.running()) return;
  sensing::DepthCamera camera;
  try {
    camera = sensing::read_camera(camera_file);
    sensing::check_camera(camera, pile_->pile.spec.walls, camera_file);
  } catch (const std::exception& e) {
    return status.error(e.what());
  }
  status.info("sensing the pile with the " + camera.model + " (" + std::string(sensing::name(noise)) + " noise)");
  sense_job_.start([part = *doc.data.part, pile = pile_->pile, camera, noise](JobControl& control) {
    control.stage = "rendering, noise, pose estimation";
    sensing::Sensor sensor(camera, part.mesh);
    sensing::SensingOptions o;
    o.noise = noise;
    o.seed = pile.spec.seed;
    SensedResult r{sensor.sense(pile, o), {}};
    r.cloud = sensing::point_cloud(r.sensed.frame, camera);
    return r;
  });
}

void Session::wait_for_sensing() {
  sense_job_.wait();
  poll_sensing();
}

void Session::poll_sensing() {
  collect(sense_job_, "sensing", "sensing cancelled", [this](SensedResult r) {
    sensed_ = std::move(r);
    show_pile = true;
    status.info("sensed: " + sensed_summary());
  });
}

std::string Session::sensed_summary() const {
  if (!sensed_) return "";
  const sensing::SensedPile& s = sensed_->sensed;
  char text[200];
  std::snprintf(text, sizeof text, "%zu parts estimated; %d of %d visible parts found (recall %.2f)", s.estimated.poses.size(),
                s.found(), s.visible(), s.recall());
  return text;
}

}  // namespace pinch::studio
