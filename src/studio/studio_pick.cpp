// The studio's picks: the pile's best option picked in Bullet or MuJoCo on a worker thread and played back in the pile view.
#include <imgui.h>

#include <cmath>
#include <cstdio>

#include "pinch/bin_picking/pile.h"
#include "studio_app.h"

namespace pinch::studio {

namespace {
constexpr double kFrameSpacing = 1.0 / 30.0;  // s of the pick's clock between recorded frames
}

void StudioApp::pick_best() {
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

void StudioApp::wait_for_pick() {
  pick_job_.wait();
  poll_pick();
}

void StudioApp::poll_pick() {
  if (!pick_job_.ready()) return;
  try {
    auto taken = pick_job_.take();
    if (!taken) return status.info("pick cancelled");
    pick_ = std::move(taken);
    show_pile = true;
    pick_playing = true;
    show_pick_at(pick_->result.frames.empty() ? 0.0 : pick_->result.frames.front().time);
    status.info("pick: " + pick_summary());
  } catch (const std::exception& e) {
    status.error(std::string("pick: ") + e.what());
  }
  dirty_ = true;
}

void StudioApp::show_pick_at(double time) {
  if (!pick_ || pick_->result.frames.empty()) return;
  const auto& frames = pick_->result.frames;
  std::size_t k = 0;
  while (k + 1 < frames.size() && frames[k + 1].time <= time + 1e-9) ++k;
  pick_time_ = time;
  if (k != pick_frame_) dirty_ = true;
  pick_frame_ = k;
}

void StudioApp::advance_pick(double seconds) {
  if (!pick_playing || !pick_ || pick_->result.frames.empty()) return;
  show_pick_at(pick_time_ + seconds);
  if (pick_frame_ + 1 >= pick_->result.frames.size()) pick_playing = false;
}

std::string StudioApp::pick_summary() const {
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

void StudioApp::ui_pick() {
  const bool busy = pick_job_.running();
  ImGui::BeginDisabled(busy || !pile_ || pile_->best_part < 0);
  int engine = static_cast<int>(pick_engine);
  const char* engines[] = {"Bullet", "MuJoCo"};
  if (ImGui::Combo("engine", &engine, engines, 2)) pick_engine = static_cast<bin_picking::PickEngine>(engine);
  if (ImGui::Button("Pick the best option")) pick_best();
  ImGui::EndDisabled();
  if (busy) {
    ImGui::SameLine();
    if (ImGui::SmallButton("cancel pick")) pick_job_.cancel();
    ImGui::ProgressBar(float(pick_job_.progress()), ImVec2(-1, 0), pick_job_.stage());
  }
  if (!pick_ || pick_->result.frames.empty()) return;
  const auto& frames = pick_->result.frames;
  if (ImGui::Button(pick_playing ? "pause" : "play")) {
    if (!pick_playing && pick_frame_ + 1 >= frames.size()) show_pick_at(frames.front().time);
    pick_playing = !pick_playing;
  }
  ImGui::SameLine();
  float t = static_cast<float>(pick_time_);
  if (ImGui::SliderFloat("pick time (s)", &t, float(frames.front().time), float(frames.back().time), "%.2f")) {
    pick_playing = false;
    show_pick_at(t);
  }
  ImGui::TextWrapped("%s", pick_summary().c_str());
}

}  // namespace pinch::studio
