// The studio's sensed view: the pile seen by a depth camera on a worker thread, then the estimates over the true
// parts or the cloud in the pile view, and the pose error of an inspected part.
#include <imgui.h>

#include <cstdio>

#include "pinch/sensing/sensed_figures.h"
#include "studio_app.h"

namespace pinch::studio {

void StudioApp::sense_pile() {
  if (!pile_ || !doc.data.part) return status.error("sensing needs a pile");
  if (sense_job_.running()) return;
  sensing::DepthCamera camera;
  try {
    camera = sensing::read_camera(sensed_panel.camera_path);
    sensing::check_camera(camera, pile_->pile.spec.walls, sensed_panel.camera_path);
  } catch (const std::exception& e) {
    return status.error(e.what());
  }
  const auto noise = static_cast<sensing::NoiseModel>(sensed_panel.noise);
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

void StudioApp::wait_for_sensing() {
  sense_job_.wait();
  poll_sensing();
}

void StudioApp::poll_sensing() {
  if (!sense_job_.ready()) return;
  try {
    auto taken = sense_job_.take();
    if (!taken) return status.info("sensing cancelled");
    sensed_ = std::move(taken);
    show_pile = true;
    status.info("sensed: " + sensed_summary());
  } catch (const std::exception& e) {
    status.error(std::string("sensing: ") + e.what());
  }
  dirty_ = true;
}

std::string StudioApp::sensed_summary() const {
  if (!sensed_) return "";
  const sensing::SensedPile& s = sensed_->sensed;
  char text[200];
  std::snprintf(text, sizeof text, "%zu parts estimated; %d of %d visible parts found (recall %.2f)", s.estimated.poses.size(),
                s.found(), s.visible(), s.recall());
  return text;
}

// the pile view while a sensed pile is shown: its estimates over the true parts, or its cloud
bool StudioApp::sensed_draw_list(render::DrawList& list) const {
  if (!sensed_ || !pile_ || sensed_panel.show == SensedPanel::Show::kTruth || !doc.data.part) return false;
  list = sensed_panel.show == SensedPanel::Show::kCloud
             ? sensing::cloud_draw_list(sensed_->cloud, sensing::pile_view(doc.data.part->mesh, pile_->pile), 4.0)
             : sensing::overlay_draw_list(doc.data.part->mesh, pile_->pile, sensed_->sensed);
  return true;
}

void StudioApp::ui_sensed() {
  if (!pile_) return;  // a depth camera looks at a pile: nothing to show before there is one
  const bool busy = sense_job_.running();
  ImGui::BeginDisabled(busy);
  ImGui::InputText("camera", sensed_panel.camera_path, sizeof sensed_panel.camera_path);
  const char* noises[] = {"no noise", "Dex-Net 2.0", "Nguyen et al. 2012", "dropout"};
  ImGui::Combo("noise", &sensed_panel.noise, noises, 4);
  if (ImGui::Button("Sense the pile")) sense_pile();
  ImGui::EndDisabled();
  if (busy) ImGui::ProgressBar(float(sense_job_.progress()), ImVec2(-1, 0), sense_job_.stage());
  if (!sensed_) return;
  int show = static_cast<int>(sensed_panel.show);
  bool changed = ImGui::RadioButton("true pile", &show, 0);
  ImGui::SameLine();
  changed |= ImGui::RadioButton("estimates", &show, 1);
  ImGui::SameLine();
  changed |= ImGui::RadioButton("cloud", &show, 2);
  if (changed) sensed_panel.show = static_cast<SensedPanel::Show>(show), dirty_ = true;
  ImGui::TextWrapped("%s", sensed_summary().c_str());
  const auto& truth = sensed_->sensed.truth;
  ImGui::SliderInt("inspect part", &sensed_panel.inspected, -1, static_cast<int>(truth.size()) - 1);
  if (sensed_panel.inspected >= 0 && sensed_panel.inspected < static_cast<int>(truth.size())) {
    const sensing::TruePartView& t = truth[sensed_panel.inspected];
    if (t.estimate < 0) ImGui::Text("part %d: %s, not estimated", sensed_panel.inspected, t.visible ? "visible" : "hidden");
    else ImGui::Text("part %d: estimate %d off by %.2f mm and %.2f deg", sensed_panel.inspected, t.estimate, t.error.translation_mm,
                     t.error.rotation_deg);
  }
}

}  // namespace pinch::studio
