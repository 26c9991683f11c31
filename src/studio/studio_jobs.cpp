// pinch-studio's background jobs: generation (streamed), skeleton suggestion and piles, started and collected per frame.
#include "studio_app.h"

#include <algorithm>
#include <cmath>

#include "pinch/bin_picking/pile.h"
#include "pinch/collide/scene_collider.h"
#include "pinch/grasp/generate.h"
#include "pinch/grasp/select.h"

namespace pinch::studio {

void StudioApp::generate() {
  if (!doc.data.part) return status.error("no part");
  try {
    grasp::check_skeleton(*doc.data.part, doc.editor.skeleton(), doc.params, "skeleton");
    if (doc.editor.skeleton().segments.empty()) throw std::runtime_error("the skeleton has no segment: click on the part to add nodes");
    worker_.start(*doc.data.part, doc.editor.skeleton(), doc.gripper, doc.params);
    // the old set steps aside while the new one streams in as preview glyphs; a cancelled run brings it back
    if (doc.data.database) previous_database_ = std::move(doc.data.database);
    doc.data.database.reset();
    scene.inspect = -1;
    preview_version_ = 0;
    status.info("generating");
  } catch (const std::exception& e) {
    status.error(e.what());
  }
}

void StudioApp::make_pile(unsigned seed) {
  if (!doc.data.part || !doc.data.database || !doc.data.database->scores.present())
    return status.error("a pile needs a part and a generated grasp set");
  if (doc.editor.skeleton().segments.empty()) return status.error("a pile needs the skeleton (its convex pieces)");
  pile_seed = seed;
  io::GraspSelection top;
  for (std::size_t i : grasp::top_by_quality(*doc.data.database, 10.0)) {
    const auto& g = doc.data.database->samples[i];
    const auto& sc = doc.data.database->scores;
    top.grasps.push_back({g.index, g.pose, sc.q[i], sc.r[i], sc.Q[i]});
  }
  top.gripper_json = doc.data.database->gripper_json;
  top.rule = "top 10% by Q";
  status.info("simulating pile " + std::to_string(seed));
  pile_job_.start([part = *doc.data.part, skel = doc.editor.skeleton(), gripper = doc.gripper, nominal = doc.nominal,
                   top = std::move(top), seed, candidates = scene.candidates](JobControl& control) {
    control.stage = "simulating the pile";
    core::PileSpec spec;
    spec.seed = seed;
    PileResult r;
    r.pile = bin_picking::simulate_pile(part.solid(), skel, part.report.centre_of_mass, spec);
    r.pile.part_file = part.file;
    control.progress = 0.8, control.stage = "rating its candidates";
    const collide::SceneCollider scene(part.mesh, r.pile.poses, gripper, r.pile.spec.walls);
    std::vector<Eigen::Isometry3d> g, n;
    for (const auto& x : top.grasps) g.push_back(x.pose);
    for (const auto& x : nominal) n.push_back(x.pose());
    bin_picking::EvaluateOptions eo;
    eo.candidates = candidates;
    const bin_picking::PileRating rated = bin_picking::evaluate_pile(scene, r.pile, g, eo);
    r.valid_g = rated.valid_options();
    r.valid_n = n.empty() ? 0 : bin_picking::evaluate_pile(scene, r.pile, n).valid_options();
    r.g = g.size();
    r.n = n.size();
    r.shown = bin_picking::shown_options(rated, r.pile, g);  // the view shows this rating, not another
    if (!rated.ranked.empty()) {
      r.best_part = rated.ranked[0].part;
      r.best_grasp = r.pile.poses[r.best_part] * g[rated.ranked[0].best];
    }
    r.top = std::move(top);
    return r;
  });
}

void StudioApp::suggest_skeleton() {
  if (!doc.data.part) return status.error("no part");
  if (suggest_job_.start([part = *doc.data.part](JobControl& control) {
        control.stage = "mean-curvature flow";
        return geom::suggest_skeleton(part);
      }))
    status.info("suggesting a skeleton (mean-curvature flow)");
}

void StudioApp::wait_for_suggestion() {
  suggest_job_.wait();
  poll_suggestion();
}

void StudioApp::poll_suggestion() {
  if (!suggest_job_.ready()) return;
  const bool cancelled = suggest_job_.cancel_requested();
  try {
    const auto taken = suggest_job_.take();
    if (!taken) {
      if (cancelled) status.info("skeleton suggestion cancelled");
      return;
    }
    const geom::SkeletonSuggestion& s = *taken;
    doc.editor.replace(s.skeleton);
    status.info("suggested " + std::to_string(s.skeleton.segments.size()) + " segments (Ctrl+Z undoes)");
    for (const auto& w : s.warnings) status.text += "; " + w;
  } catch (const std::exception& e) {
    status.error(e.what());
  }
}

void StudioApp::wait_for_pile() {
  pile_job_.wait();
  poll_pile();
}

void StudioApp::poll_pile() {
  if (!pile_job_.ready()) return;
  try {
    auto taken = pile_job_.take();
    if (!taken) return status.info("pile " + std::to_string(pile_seed) + " cancelled");
    pile_ = std::move(taken);
    pick_.reset();  // a pick belongs to the pile it was made in
    pick_playing = false;
    camera.standard(render::ViewDirection::kIso);
    fit_view(pile_->pile.poses);  // frame the whole pile
    status.info("pile " + std::to_string(pile_seed) + ": {G} " + std::to_string(pile_->valid_g) + " valid picking options (" +
             std::to_string(pile_->g) + " grasps), {N} " + std::to_string(pile_->valid_n) + " (" + std::to_string(pile_->n) + " grasps)");
    show_pile = true;
  } catch (const std::exception& e) {
    status.error(std::string("pile: ") + e.what());
  }
  dirty_ = true;
}

void StudioApp::poll_worker() {
  // streamed glyphs: at most ten rebuilds a second, so drawing them never slows the UI down
  const auto now = std::chrono::steady_clock::now();
  if (worker_.running() && now - preview_shown_ > std::chrono::milliseconds(100) &&
      worker_.take_preview(preview_, preview_version_)) {
    preview_shown_ = now;
    doc.data.selection = preview_;
    dirty_ = true;
  }
  if (auto r = worker_.take_result()) {
    doc.data.selection.reset();
    previous_database_.reset();
    doc.data.database = std::move(*r);
    const auto& sc = doc.data.database->scores;
    status.info("generated " + std::to_string(doc.data.database->samples.size()) + " samples: " +
             std::to_string(doc.data.database->feasible()) + " feasible, " + std::to_string(sc.count(core::GraspScores::kStable)) +
             " stable, " + std::to_string(sc.count(core::GraspScores::kRobust)) + " robust");
    dirty_ = true;
  }
  if (std::string e = worker_.take_error(); !e.empty()) {
    status.error(e);
    doc.data.selection.reset();
    if (previous_database_) doc.data.database = std::move(previous_database_);
    previous_database_.reset();
    dirty_ = true;
  }
}

}  // namespace pinch::studio
