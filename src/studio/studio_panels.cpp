// pinch-studio's menus and panels (ImGui): parameters, gripper, view, inspector and piles, the status line.
#include "studio_app.h"
#include "commands.h"

#include <filesystem>
#include <imgui.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <string_view>

#include "pinch/core/gripper_dimensions.h"
#include "pinch/core/param_table.h"
#include "pinch/grasp/load_resistance.h"
#include "pinch/grasp/measures.h"
#include "pinch/grasp/generate.h"
#include "pinch/grasp/select.h"

namespace pinch::studio {

void StudioApp::track_edit() {
  // one undo step per widget use: from when it is grabbed to when it is let go
  if (ImGui::IsItemActivated()) doc.begin_edit();
  if (ImGui::IsItemDeactivated()) doc.end_edit();
}

void StudioApp::ui_menu() {
  if (!ImGui::BeginMainMenuBar()) return;
  if (ImGui::BeginMenu("File")) {
    menu_item(*this, "open");
    ImGui::InputText("part", open_path_, sizeof open_path_);
    if (ImGui::MenuItem("Open the part at this path")) open_part(open_path_);
    if (ImGui::BeginMenu("Recent parts", !recent.empty())) {
      for (const auto& r : recent)
        if (ImGui::MenuItem(r.c_str())) {
          open_part(r);
          break;
        }
      ImGui::EndMenu();
    }
    ImGui::InputText("skeleton", save_path_, sizeof save_path_);
    menu_item(*this, "load-skeleton");
    menu_item(*this, "save-skeleton");
    ImGui::InputText("session", session_path_, sizeof session_path_);
    menu_item(*this, "save-session");
    menu_item(*this, "load-session");
    menu_item(*this, "quit");
    ImGui::EndMenu();
  }
  for (const char* menu : {"Edit", "View"})
    if (ImGui::BeginMenu(menu)) {
      menu_items(*this, menu);
      ImGui::EndMenu();
    }
  ImGui::EndMainMenuBar();
}

void StudioApp::ui_inspector() {
  ImGui::SetNextWindowPos(ImVec2(float(width_ - kRightPanelWidth - 10), kMenuHeight), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(kRightPanelWidth, 330), ImGuiCond_FirstUseEver);
  ImGui::Begin("Inspect and piles");
  int m = mode == Mode::kSkeleton ? 0 : 1;
  ImGui::RadioButton("click adds nodes", &m, 0);
  ImGui::SameLine();
  ImGui::RadioButton("click inspects", &m, 1);
  mode = m == 0 ? Mode::kSkeleton : Mode::kInspect;
  // the pile's controls come first and are always drawn (disabled when they cannot act), so they stay where they
  // are while the inspected grasp and {N} below them grow
  int seed = static_cast<int>(pile_seed);
  ImGui::InputInt("pile seed", &seed);
  pile_seed = static_cast<unsigned>(std::max(1, seed));
  const bool busy = pile_job_.running();
  ImGui::BeginDisabled(busy);
  if (ImGui::Button("Make pile and rate {G}, {N}")) make_pile(pile_seed);
  ImGui::SameLine();
  ImGui::BeginDisabled(!pile_);
  if (ImGui::Button("next")) make_pile(pile_seed + 1);
  ImGui::EndDisabled();
  ImGui::EndDisabled();
  ImGui::BeginDisabled(!pile_);
  if (ImGui::Checkbox("show the pile", &show_pile)) dirty_ = true;
  ImGui::EndDisabled();
  ImGui::SameLine();
  if (busy && ImGui::SmallButton("cancel pile")) pile_job_.cancel();
  ImGui::ProgressBar(busy ? float(pile_job_.progress()) : 0.0f, ImVec2(-1, 0), busy ? pile_job_.stage() : "");
  ui_pick();
  ui_sensed();
  ImGui::Separator();
  if (doc.data.database && scene.inspect >= 0 && scene.inspect < static_cast<long>(doc.data.database->samples.size())) {
    const auto& g = doc.data.database->samples[scene.inspect];
    const auto& sc = doc.data.database->scores;
    ImGui::Text("sample %ld: segment %d, d %d, theta %d, phi %d", scene.inspect, g.index.segment, g.index.i_d, g.index.i_theta,
                g.index.i_phi);
    ImGui::Text("status %s, %u contacts", std::string(core::to_string(g.status)).c_str(), g.contact_count);
    if (sc.present()) ImGui::Text("q %.4g  r %.4g  Q %.4g", sc.q[scene.inspect], sc.r[scene.inspect], sc.Q[scene.inspect]);
    if (static_cast<std::size_t>(scene.inspect) < sc.lambda.size())
      ImGui::Text("lambda %.3g (%s binds; %.3g kg, straight down)", sc.lambda[scene.inspect],
                  std::string(grasp::name(static_cast<grasp::BindingLimit>(sc.binding[scene.inspect]))).c_str(), sc.mass);
    for (const auto& [name, values] : sc.columns) ImGui::Text("%s %.4g", name.c_str(), values[scene.inspect]);
    if (ImGui::Button("Add as nominal grasp")) add_nominal();
  }
  if (doc.data.database && ImGui::Button("Inspect the best grasp")) inspect_best();
  ImGui::Separator();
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
  ImGui::InputText("##nominal", nominal_path_, sizeof nominal_path_);
  ImGui::SameLine();
  if (ImGui::Button("Save {N}")) save_nominal(nominal_path_);
  ImGui::End();
}

void StudioApp::ui_panels() {
  ui_inspector();
  ui_parameters();
  ui_skeleton();
  ui_status();
}

void StudioApp::ui_parameters() {
  ImGui::SetNextWindowPos(ImVec2(8, kMenuHeight), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(kLeftPanelsRight - 16, 330), ImGuiCond_FirstUseEver);
  ImGui::Begin("Parameters");
  ui_part_line();
  // Generate (or Cancel) and its progress first, each always one row, so neither moves as the panel grows
  if (worker_.running()) {
    if (ImGui::Button("Cancel", ImVec2(-1, 0))) worker_.cancel();
    char rate[64] = "";
    if (worker_.samples_per_second() > 0) std::snprintf(rate, sizeof rate, "%s, %.0f samples/s", worker_.stage(), worker_.samples_per_second());
    ImGui::ProgressBar(float(worker_.progress()), ImVec2(-1, 0), rate[0] ? rate : worker_.stage());
  } else {
    ImGui::BeginDisabled(!doc.data.part || doc.editor.skeleton().segments.empty());
    if (ImGui::Button(with_shortcut("generate").c_str(), ImVec2(-1, 0))) generate();
    ImGui::EndDisabled();
    ImGui::ProgressBar(0.0f, ImVec2(-1, 0), doc.data.database ? "done" : "not generated");
  }
  ui_parameter_widgets();
  if (doc.data.part && !doc.editor.skeleton().segments.empty()) {
    try {
      const core::GridShape g = grasp::plan_grid(*doc.data.part, doc.editor.skeleton(), doc.params);
      ImGui::Text("R %.2f mm, dtheta = dphi = %.3f rad", g.average_radius, g.delta_theta);
      ImGui::Text("%zu samples (%d x %d per position)", g.total, g.n_theta, g.n_phi);
    } catch (const std::exception& e) {
      ImGui::TextWrapped("%s", e.what());
    }
  }
  ui_view_options();
  ImGui::End();
}

void StudioApp::ui_parameter_widgets() {
  // the parameter table's rows that are always a number; the derived ones (R, Δθ, Δφ, a) are shown below as text.
  // The paper's come first; the load's and the Monte Carlo's (from "density" on) sit under a header of their own
  bool load_rows = false;
  for (const core::RealParam& r : core::kRealParams) {
    if (r.derived) continue;
    if (!load_rows && std::string_view(r.key) == "density") {
      load_rows = true;
      if (!ImGui::CollapsingHeader("load (lambda) and Monte Carlo (p_hold)")) break;
    }
    double& v = doc.params.*r.field;
    const std::string label = *r.unit ? std::string(r.label) + " (" + r.unit + ")" : std::string(r.label);
    // a drag's step follows the value, so that 0.01 mm and 100 mm are both a short drag away
    ImGui::DragScalar(label.c_str(), ImGuiDataType_Double, &v, float(std::max(0.01, 0.01 * v)), &r.lo, &r.hi, "%.3g",
                      ImGuiSliderFlags_AlwaysClamp);
    track_edit();
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", core::help_with_default(r).c_str());
  }
  int rho[3] = {doc.params.rho[0], doc.params.rho[1], doc.params.rho[2]};
  if (ImGui::InputInt3(core::kRho.label, rho))
    for (int k = 0; k < 3; ++k) doc.params.rho[k] = std::clamp(rho[k] | 1, core::kRho.lo, core::kRho.hi);  // odd: centred
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", core::kRho.help);
  track_edit();
  if (ImGui::TreeNode("Gripper (mm)")) {
    ImGui::TextWrapped("%s", doc.gripper.name.c_str());
    if (ImGui::Button("Open gripper file...")) open_gripper_browser();
    ImGui::SameLine();
    if (ImGui::Button("Box gripper")) use_box_gripper();
    if (!gripper_files_.empty() && ImGui::BeginCombo("switch to", "opened gripper files")) {
      for (const std::string& f : gripper_files_)
        if (ImGui::Selectable(std::filesystem::path(f).filename().string().c_str())) open_gripper(f);
      ImGui::EndCombo();
    }
    if (doc.gripper.meshes) {  // a described hand: its figures, read from its description
      const auto& m = *doc.gripper.meshes;
      ImGui::Text("opening %.1f mm, Psi_g z %.1f to %.1f mm", doc.gripper.max_opening, doc.gripper.insertion_depth - doc.gripper.pad_length,
                  doc.gripper.insertion_depth);
      ImGui::Text("triangles: fingers %zu, %zu, palm %zu", m.solids[0].triangles.size(), m.solids[1].triangles.size(), m.solids[2].triangles.size());
      if (!m.pad_path.empty()) ImGui::Text("pads move %.1f mm along the approach closing", m.pad_path.back()[1]);
      ImGui::TreePop();
      return;
    }
    for (const core::GripperDimension& d : core::kGripperDimensions) {
      ImGui::DragScalar(d.label, ImGuiDataType_Double, &(doc.gripper.*d.field), 0.1f, &d.lo, &d.hi, "%.1f",
                        ImGuiSliderFlags_AlwaysClamp);
      track_edit();
    }
    doc.gripper.insertion_depth = std::min(doc.gripper.insertion_depth, doc.gripper.pad_length);
    ImGui::TreePop();
  }
}

void StudioApp::ui_view_options() {
  int f = static_cast<int>(scene.filter);
  if (ImGui::Combo("show", &f, render::kGlyphFilterNames.data(), int(render::kGlyphFilterNames.size())))
    scene.filter = static_cast<render::GlyphFilter>(f), dirty_ = true;
  if (scene.filter == render::GlyphFilter::kTop) {
    float t = float(scene.top_percent);
    if (ImGui::SliderFloat("top %", &t, 1.0f, 100.0f, "%.0f %%")) scene.top_percent = t, dirty_ = true;
  }
  const std::vector<std::string> choices = doc.colour_by_choices();
  std::vector<const char*> names;
  int c = 0;
  for (const std::string& m : choices) {
    if (m == scene.colour_by) c = static_cast<int>(names.size());
    names.push_back(m.c_str());
  }
  if (!names.empty() && ImGui::Combo("colour by", &c, names.data(), int(names.size())))
    scene.colour_by = names[c], dirty_ = true;
  if (doc.data.database) {
    const auto& db = *doc.data.database;
    const auto& sc = db.scores;
    const double n = double(db.samples.size());
    if (ImGui::BeginTable("table2", 3, ImGuiTableFlags_Borders)) {
      auto row = [&](const char* name, std::size_t k) {
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(name);
        ImGui::TableNextColumn();
        ImGui::Text("%zu", k);
        ImGui::TableNextColumn();
        ImGui::Text("%.1f %%", 100.0 * double(k) / std::max(1.0, n));
      };
      row("samples", db.samples.size());
      row("feasible", db.feasible());
      row("stable", sc.count(core::GraspScores::kStable));
      row("robust", sc.count(core::GraspScores::kRobust));
      ImGui::EndTable();
    }
    std::vector<float> hist(20, 0.0f);
    double qmax = 0;
    for (std::size_t i = 0; i < sc.Q.size(); ++i) qmax = std::max(qmax, sc.Q[i]);
    for (std::size_t i = 0; i < sc.Q.size(); ++i)
      if (sc.flags[i] & core::GraspScores::kRobust) hist[std::min<std::size_t>(19, std::size_t(sc.Q[i] / std::max(qmax, 1e-300) * 20))] += 1;
    ImGui::PlotHistogram("Q of robust", hist.data(), 20, 0, nullptr, 0.0f, FLT_MAX, ImVec2(0, 50));
  }
  float a = float(scene.part_alpha);
  if (ImGui::SliderFloat("part opacity", &a, 0.05f, 1.0f)) scene.part_alpha = a, dirty_ = true;
  if (ImGui::Checkbox("wireframe", &scene.wireframe)) dirty_ = true;
}

void StudioApp::ui_skeleton() {
  ImGui::SetNextWindowPos(ImVec2(8, 366), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(kLeftPanelsRight - 16, 200), ImGuiCond_FirstUseEver);
  ImGui::Begin("Skeleton");
  const auto& sk = doc.editor.skeleton();
  ImGui::Text("%zu nodes, %zu segments, %.1f mm", sk.nodes.size(), sk.segments.size(), sk.total_length());
  if (suggest_job_.running()) {
    if (ImGui::Button("Cancel the suggestion")) suggest_job_.cancel();
    ImGui::SameLine();
    ImGui::TextUnformatted(suggest_job_.stage());
  } else {
    ImGui::BeginDisabled(!find_command("suggest")->enabled(*this));
    if (ImGui::Button(with_shortcut("suggest").c_str())) suggest_skeleton();
    ImGui::EndDisabled();
  }
  if (doc.editor.active() >= 0) {
    Eigen::Vector3f p = sk.nodes[doc.editor.active()].cast<float>();
    ImGui::Text("node %d (mm, part frame)", doc.editor.active());
    if (ImGui::InputFloat3("##node", p.data(), "%.2f", ImGuiInputTextFlags_EnterReturnsTrue))
      doc.editor.move_node(doc.editor.active(), p.cast<double>(), true);
    if (ImGui::Button(with_shortcut("delete-node").c_str())) find_command("delete-node")->run(*this);
  }
  for (std::size_t i = 0; i < sk.segments.size(); ++i) {
    const int n = static_cast<int>(std::floor(sk.length(static_cast<int>(i)) / doc.params.delta_d)) + 1;
    ImGui::Text("s%zu: %d-%d  %.1f mm  %d positions", i, sk.segments[i][0], sk.segments[i][1], sk.length(static_cast<int>(i)), n);
  }
  ImGui::End();
}

void StudioApp::ui_status() {
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(ImVec2(vp->Pos.x, vp->Pos.y + vp->Size.y - 24));
  ImGui::SetNextWindowSize(ImVec2(vp->Size.x, 24));
  ImGui::Begin("status", nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoInputs | ImGuiWindowFlags_NoSavedSettings);
  ImGui::TextUnformatted(status.text.c_str());
  ImGui::End();
}

}  // namespace pinch::studio
