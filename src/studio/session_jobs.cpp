// The session's grasp jobs: generation (streamed), the skeleton suggestion, inspection and {N}; and the per-frame poll
// that collects every job.
#include "session.h"

#include <algorithm>
#include <cmath>

#include "pinch/grasp/generate.h"

namespace pinch::studio {

void Session::generate() {
  if (!doc.data.part) return status.error("no part");
  try {
    grasp::check_skeleton(*doc.data.part, doc.editor.skeleton(), doc.params, "skeleton");
    if (doc.editor.skeleton().segments.empty()) throw std::runtime_error("the skeleton has no segment: click on the part to add nodes");
    if (generation_.running()) {  // a new generation replaces a running one
      generation_.cancel();
      generation_.wait();
      (void)generation_.take();
    }
    generation_.start(generation_work(*doc.data.part, doc.editor.skeleton(), doc.gripper, doc.params, preview_));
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

void Session::wait_for_generation() {
  generation_.wait();
  poll_generation();
}

void Session::poll_generation() {
  // streamed glyphs: at most ten rebuilds a second, so drawing them never slows the UI down
  const auto now = std::chrono::steady_clock::now();
  if (generation_.running() && !generation_.ready() && now - preview_shown_ > std::chrono::milliseconds(100)) {
    io::GraspSelection shown;
    if (preview_->take(shown, preview_version_)) {
      preview_shown_ = now;
      doc.data.selection = std::move(shown);
      touch();
    }
  }
  if (!generation_.ready()) return;
  const bool cancelled = generation_.cancel_requested();
  try {
    auto set = generation_.take();
    if (!set) throw std::runtime_error(cancelled ? "generation cancelled" : "generation stopped");
    doc.data.selection.reset();
    previous_database_.reset();
    doc.data.database = std::move(*set);
    const auto& sc = doc.data.database->scores;
    status.info("generated " + std::to_string(doc.data.database->samples.size()) + " samples: " +
                std::to_string(doc.data.database->feasible()) + " feasible, " + std::to_string(sc.count(core::GraspScores::kStable)) +
                " stable, " + std::to_string(sc.count(core::GraspScores::kRobust)) + " robust");
  } catch (const std::exception& e) {
    status.error(e.what());
    doc.data.selection.reset();
    if (previous_database_) doc.data.database = std::move(previous_database_);
    previous_database_.reset();
  }
  touch();
}

void Session::suggest_skeleton() {
  if (!doc.data.part) return status.error("no part");
  if (suggest_job_.start([part = *doc.data.part](JobControl& control) {
        control.stage = "mean-curvature flow";
        return geom::suggest_skeleton(part);
      }))
    status.info("suggesting a skeleton (mean-curvature flow)");
}

void Session::wait_for_suggestion() {
  suggest_job_.wait();
  poll_suggestion();
}

void Session::poll_suggestion() {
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

void Session::inspect_best() {
  if (!doc.data.database || !doc.data.database->scores.present()) return;
  // by Q; when nothing is robust (Q = 0 everywhere), by stability q
  const auto& sc = doc.data.database->scores;
  const auto& v = *std::max_element(sc.Q.begin(), sc.Q.end()) > 0 ? sc.Q : sc.q;
  scene.inspect = static_cast<long>(std::max_element(v.begin(), v.end()) - v.begin());
  touch();
}

bool Session::add_nominal() {
  if (!doc.data.database || scene.inspect < 0) return status.error("inspect a grasp first"), false;
  const Eigen::Isometry3d& T = doc.data.database->samples[scene.inspect].pose;
  doc.edit([&] {
    doc.nominal.push_back({"N" + std::to_string(doc.nominal.size() + 1), T.translation(), T.linear().col(2), T.linear().col(0)});
  });
  status.info("nominal grasp " + doc.nominal.back().name + " = sample " + std::to_string(scene.inspect));
  return true;
}

void Session::poll() {
  poll_generation();
  poll_pile();
  poll_pick();
  poll_sensing();
  poll_suggestion();
}

}  // namespace pinch::studio
