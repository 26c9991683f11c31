// The studio's "Inspect and piles" panel: the click mode, piles with their pick and depth camera, the inspected
// grasp and the nominal grasps {N}.
#include <imgui.h>

#include <algorithm>
#include <string>

#include "pinch/grasp/load_resistance.h"
#include "pinch/grasp/measures.h"
#include "studio_app.h"

namespace pinch::studio {

void InspectorPanel::draw(StudioApp& app) {
  ImGui::SetNextWindowPos(ImVec2(float(app.viewport.width() - kRightPanelWidth - 10), kMenuHeight), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(kRightPanelWidth, 330), ImGuiCond_FirstUseEver);
  ImGui::Begin("Inspect and piles");
  int m = app.mode == StudioApp::Mode::kSkeleton ? 0 : 1;
  ImGui::RadioButton("click adds nodes", &m, 0);
  ImGui::SameLine();
  ImGui::RadioButton("click inspects", &m, 1);
  app.mode = m == 0 ? StudioApp::Mode::kSkeleton : StudioApp::Mode::kInspect;
  // the pile's controls come first and are always drawn (disabled when they cannot act), so they stay where they
  // are while the inspected grasp and {N} below them grow
  pile_controls(app);
  pick_controls(app);
  sensed_controls(app);
  ImGui::Separator();
  inspected_grasp(app);
  ImGui::Separator();
  nominal_list(app);
  ImGui::End();
}

void InspectorPanel::pile_controls(StudioApp& app) {
  Session& session = app.session;
  int seed = static_cast<int>(session.pile_seed);
  ImGui::InputInt("pile seed", &seed);
  session.pile_seed = static_cast<unsigned>(std::max(1, seed));
  Job<PileResult>& job = session.pile_job();
  const bool busy = job.running();
  ImGui::BeginDisabled(busy);
  ImGui::Checkbox("plan for hold", &session.plan_for_hold);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("rate the options as pinch clear --plan-for-hold does: every robust grasp, by lambda as the part "
                      "lies, with the lift, reach, approach path and closing checks and the turn toward straight down");
  if (ImGui::Button("Make pile and rate {G}, {N}")) session.make_pile(session.pile_seed);
  ImGui::SameLine();
  ImGui::BeginDisabled(!session.pile());
  if (ImGui::Button("next")) session.make_pile(session.pile_seed + 1);
  ImGui::EndDisabled();
  ImGui::EndDisabled();
  ImGui::BeginDisabled(!session.pile());
  if (ImGui::Checkbox("show the pile", &session.show_pile)) session.touch();
  ImGui::EndDisabled();
  ImGui::SameLine();
  if (busy && ImGui::SmallButton("cancel pile")) job.cancel();
  ImGui::ProgressBar(busy ? float(job.progress()) : 0.0f, ImVec2(-1, 0), busy ? job.stage() : "");
}

void InspectorPanel::pick_controls(StudioApp& app) {
  Session& session = app.session;
  Job<PickPlayback>& job = session.pick_job();
  const bool busy = job.running();
  ImGui::BeginDisabled(busy || !session.pile() || session.pile()->best_part < 0);
  int engine = static_cast<int>(session.pick_engine);
  const char* engines[] = {"Bullet", "MuJoCo"};
  if (ImGui::Combo("engine", &engine, engines, 2)) session.pick_engine = static_cast<bin_picking::PickEngine>(engine);
  if (ImGui::Button("Pick the best option")) session.pick_best();
  ImGui::EndDisabled();
  if (busy) {
    ImGui::SameLine();
    if (ImGui::SmallButton("cancel pick")) job.cancel();
    ImGui::ProgressBar(float(job.progress()), ImVec2(-1, 0), job.stage());
  }
  const auto& pick = session.pick();
  if (!pick || pick->result.frames.empty()) return;
  const auto& frames = pick->result.frames;
  if (ImGui::Button(session.pick_playing ? "pause" : "play")) {
    if (!session.pick_playing && session.pick_frame() + 1 >= frames.size()) session.show_pick_at(frames.front().time);
    session.pick_playing = !session.pick_playing;
  }
  ImGui::SameLine();
  float t = static_cast<float>(session.pick_time());
  if (ImGui::SliderFloat("pick time (s)", &t, float(frames.front().time), float(frames.back().time), "%.2f")) {
    session.pick_playing = false;
    session.show_pick_at(t);
  }
  ImGui::TextWrapped("%s", session.pick_summary().c_str());
}

void InspectorPanel::sensed_controls(StudioApp& app) {
  Session& session = app.session;
  if (!session.pile()) return;  // a depth camera looks at a pile: nothing to show before there is one
  Job<SensedResult>& job = session.sense_job();
  const bool busy = job.running();
  ImGui::BeginDisabled(busy);
  ImGui::InputText("camera", camera_path, sizeof camera_path);
  const char* noises[] = {"no noise", "Dex-Net 2.0", "Nguyen et al. 2012", "dropout"};
  ImGui::Combo("noise", &noise, noises, 4);
  if (ImGui::Button("Sense the pile")) session.sense_pile(camera_path, static_cast<sensing::NoiseModel>(noise));
  ImGui::EndDisabled();
  if (busy) ImGui::ProgressBar(float(job.progress()), ImVec2(-1, 0), job.stage());
  if (!session.sensed()) return;
  int show = static_cast<int>(session.sensed_show);
  bool changed = ImGui::RadioButton("true pile", &show, 0);
  ImGui::SameLine();
  changed |= ImGui::RadioButton("estimates", &show, 1);
  ImGui::SameLine();
  changed |= ImGui::RadioButton("cloud", &show, 2);
  if (changed) session.sensed_show = static_cast<SensedShow>(show), session.touch();
  ImGui::TextWrapped("%s", session.sensed_summary().c_str());
  const auto& truth = session.sensed()->sensed.truth;
  ImGui::SliderInt("inspect part", &sensed_part, -1, static_cast<int>(truth.size()) - 1);
  if (sensed_part >= 0 && sensed_part < static_cast<int>(truth.size())) {
    const sensing::TruePartView& t = truth[sensed_part];
    if (t.estimate < 0) ImGui::Text("part %d: %s, not estimated", sensed_part, t.visible ? "visible" : "hidden");
    else ImGui::Text("part %d: estimate %d off by %.2f mm and %.2f deg", sensed_part, t.estimate, t.error.translation_mm,
                     t.error.rotation_deg);
  }
}

void InspectorPanel::inspected_grasp(StudioApp& app) {
  Session& session = app.session;
  const Document& doc = session.doc;
  const long inspect = session.scene.inspect;
  if (doc.data.database && inspect >= 0 && inspect < static_cast<long>(doc.data.database->samples.size())) {
    const auto& g = doc.data.database->samples[inspect];
    const auto& sc = doc.data.database->scores;
    ImGui::Text("sample %ld: segment %d, d %d, theta %d, phi %d", inspect, g.index.segment, g.index.i_d, g.index.i_theta, g.index.i_phi);
    ImGui::Text("status %s, %u contacts", std::string(core::to_string(g.status)).c_str(), g.contact_count);
    if (sc.present()) ImGui::Text("q %.4g  r %.4g  Q %.4g", sc.q[inspect], sc.r[inspect], sc.Q[inspect]);
    if (static_cast<std::size_t>(inspect) < sc.lambda.size())
      ImGui::Text("lambda %.3g (%s binds; %.3g kg, straight down)", sc.lambda[inspect],
                  std::string(grasp::name(static_cast<grasp::BindingLimit>(sc.binding[inspect]))).c_str(), sc.mass);
    for (const auto& [name, values] : sc.columns) ImGui::Text("%s %.4g", name.c_str(), values[inspect]);
    if (ImGui::Button("Add as nominal grasp")) session.add_nominal();
  }
  if (doc.data.database && ImGui::Button("Inspect the best grasp")) session.inspect_best();
}

void InspectorPanel::nominal_list(StudioApp& app) {
  Session& session = app.session;
  Document& doc = session.doc;
  ImGui::Text("nominal grasps {N}: %zu", doc.nominal.size());
  for (std::size_t i = 0; i < doc.nominal.size(); ++i) {
    ImGui::PushID(static_cast<int>(i));
    ImGui::Text("%s at (%.1f, %.1f, %.1f)", doc.nominal[i].name.c_str(), doc.nominal[i].point.x(), doc.nominal[i].point.y(), doc.nominal[i].point.z());
    ImGui::SameLine();
    if (ImGui::SmallButton("remove")) {
      doc.edit([&] { doc.nominal.erase(doc.nominal.begin() + static_cast<long>(i)); });
      ImGui::PopID();
      break;
    }
    ImGui::PopID();
  }
  ImGui::InputText("##nominal", nominal_path, sizeof nominal_path);
  ImGui::SameLine();
  if (ImGui::Button("Save {N}")) session.save_nominal(nominal_path);
}

}  // namespace pinch::studio
