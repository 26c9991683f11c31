// The studio's Parameters panel: part line, Generate, the parameter table, the gripper and the view options.
#include <imgui.h>

#include <algorithm>
#include <cfloat>
#include <cstdio>
#include <filesystem>
#include <string_view>

#include "commands.h"
#include "pinch/core/gripper_dimensions.h"
#include "pinch/core/param_table.h"
#include "pinch/grasp/generate.h"
#include "studio_app.h"

namespace pinch::studio {

namespace {
// one undo step per widget use: from when it is grabbed to when it is let go
void track_edit(Document& doc) {
  if (ImGui::IsItemActivated()) doc.begin_edit();
  if (ImGui::IsItemDeactivated()) doc.end_edit();
}
}  // namespace

void ParametersPanel::draw(StudioApp& app) {
  Document& doc = app.session.doc;
  ImGui::SetNextWindowPos(ImVec2(8, kMenuHeight), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(kLeftPanelsRight - 16, 330), ImGuiCond_FirstUseEver);
  ImGui::Begin("Parameters");
  part_line(app);
  generate_row(app);
  parameter_widgets(app);
  if (doc.data.part && !doc.editor.skeleton().segments.empty()) {
    try {
      const core::GridShape g = grasp::plan_grid(*doc.data.part, doc.editor.skeleton(), doc.params);
      ImGui::Text("R %.2f mm, dtheta = dphi = %.3f rad", g.average_radius, g.delta_theta);
      ImGui::Text("%zu samples (%d x %d per position)", g.total, g.n_theta, g.n_phi);
    } catch (const std::exception& e) {
      ImGui::TextWrapped("%s", e.what());
    }
  }
  view_options(app);
  ImGui::End();
}

void ParametersPanel::part_line(StudioApp& app) {
  Session& session = app.session;
  if (!session.doc.data.part) {
    ImGui::TextUnformatted("no part: File > Open part (Ctrl+O)");
    return;
  }
  const geom::Part& p = *session.doc.data.part;
  const Eigen::Vector3d s = p.report.bounds.size();
  ImGui::Text("%.4g x %.4g x %.4g mm", s.x(), s.y(), s.z());
  // the unit is one click: the part is read again in the one chosen
  for (const char* u : {"mm", "m", "in"}) {
    ImGui::SameLine();
    const bool current = std::string(io::units_name(p.units)) == u;
    if (current) ImGui::PushStyleColor(ImGuiCol_Button, ImGui::GetStyleColorVec4(ImGuiCol_ButtonActive));
    if (ImGui::SmallButton(u) && !current) session.open_part(std::string(p.file), u);
    if (current) ImGui::PopStyleColor();
  }
  ImGui::SameLine();
  ImGui::TextUnformatted(p.units_guessed ? "(guessed)" : "");
  const auto repairs = p.repair.lines();
  ImGui::TextDisabled("%s", !p.repair.enabled ? "repair off" : repairs.empty() ? "no repair needed"
                                                                : (std::to_string(repairs.size()) + (repairs.size() == 1 ? " kind" : " kinds") + " of repair (hover)").c_str());
  if (!repairs.empty() && ImGui::IsItemHovered()) {
    ImGui::BeginTooltip();
    for (const auto& l : repairs) ImGui::TextUnformatted(l.c_str());
    ImGui::EndTooltip();
  }
}

// Generate (or Cancel) and its progress, each always one row, so neither moves as the panel grows
void ParametersPanel::generate_row(StudioApp& app) {
  Session& session = app.session;
  const Job<core::GraspSet>& job = session.generation();
  if (session.generating()) {
    if (ImGui::Button("Cancel", ImVec2(-1, 0))) session.cancel_generation();
    char rate[64] = "";
    if (job.rate() > 0) std::snprintf(rate, sizeof rate, "%s, %.0f samples/s", job.stage(), job.rate());
    ImGui::ProgressBar(float(job.progress()), ImVec2(-1, 0), rate[0] ? rate : job.stage());
  } else {
    ImGui::BeginDisabled(!session.doc.data.part || session.doc.editor.skeleton().segments.empty());
    if (ImGui::Button(with_shortcut("generate").c_str(), ImVec2(-1, 0))) session.generate();
    ImGui::EndDisabled();
    ImGui::ProgressBar(0.0f, ImVec2(-1, 0), session.doc.data.database ? "done" : "not generated");
  }
}

void ParametersPanel::parameter_widgets(StudioApp& app) {
  Document& doc = app.session.doc;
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
    track_edit(doc);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", core::help_with_default(r).c_str());
  }
  int rho[3] = {doc.params.rho[0], doc.params.rho[1], doc.params.rho[2]};
  if (ImGui::InputInt3(core::kRho.label, rho))
    for (int k = 0; k < 3; ++k) doc.params.rho[k] = std::clamp(rho[k] | 1, core::kRho.lo, core::kRho.hi);  // odd: centred
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", core::kRho.help);
  track_edit(doc);
  if (ImGui::TreeNode("Gripper (mm)")) {
    gripper_widgets(app);
    ImGui::TreePop();
  }
}

void ParametersPanel::gripper_widgets(StudioApp& app) {
  Session& session = app.session;
  Document& doc = session.doc;
  ImGui::TextWrapped("%s", doc.gripper.name.c_str());
  if (ImGui::Button("Open gripper file...")) app.browser.show(true);
  ImGui::SameLine();
  if (ImGui::Button("Box gripper")) session.use_box_gripper();
  if (!session.gripper_files.empty() && ImGui::BeginCombo("switch to", "opened gripper files")) {
    for (const std::string& f : session.gripper_files)
      if (ImGui::Selectable(std::filesystem::path(f).filename().string().c_str())) {
        session.open_gripper(std::string(f));  // a copy: opening it may add to the list being walked
        break;
      }
    ImGui::EndCombo();
  }
  if (doc.gripper.meshes) {  // a described hand: its figures, read from its description
    const auto& m = *doc.gripper.meshes;
    ImGui::Text("opening %.1f mm, Psi_g z %.1f to %.1f mm", doc.gripper.max_opening, doc.gripper.insertion_depth - doc.gripper.pad_length,
                doc.gripper.insertion_depth);
    ImGui::Text("triangles: fingers %zu, %zu, palm %zu", m.solids[0].triangles.size(), m.solids[1].triangles.size(), m.solids[2].triangles.size());
    if (!m.pad_path.empty()) ImGui::Text("pads move %.1f mm along the approach closing", m.pad_path.back()[1]);
    return;
  }
  for (const core::GripperDimension& d : core::kGripperDimensions) {
    ImGui::DragScalar(d.label, ImGuiDataType_Double, &(doc.gripper.*d.field), 0.1f, &d.lo, &d.hi, "%.1f", ImGuiSliderFlags_AlwaysClamp);
    track_edit(doc);
  }
  doc.gripper.insertion_depth = std::min(doc.gripper.insertion_depth, doc.gripper.pad_length);
}

void ParametersPanel::view_options(StudioApp& app) {
  Session& session = app.session;
  render::Scene& scene = session.scene;
  int f = static_cast<int>(scene.filter);
  if (ImGui::Combo("show", &f, render::kGlyphFilterNames.data(), int(render::kGlyphFilterNames.size())))
    scene.filter = static_cast<render::GlyphFilter>(f), session.touch();
  if (scene.filter == render::GlyphFilter::kTop) {
    float t = float(scene.top_percent);
    if (ImGui::SliderFloat("top %", &t, 1.0f, 100.0f, "%.0f %%")) scene.top_percent = t, session.touch();
  }
  const std::vector<std::string> choices = session.doc.colour_by_choices();
  std::vector<const char*> names;
  int c = 0;
  for (const std::string& m : choices) {
    if (m == scene.colour_by) c = static_cast<int>(names.size());
    names.push_back(m.c_str());
  }
  if (!names.empty() && ImGui::Combo("colour by", &c, names.data(), int(names.size())))
    scene.colour_by = names[c], session.touch();
  grasp_set_table(app);
  float a = float(scene.part_alpha);
  if (ImGui::SliderFloat("part opacity", &a, 0.05f, 1.0f)) scene.part_alpha = a, session.touch();
  if (ImGui::Checkbox("wireframe", &scene.wireframe)) session.touch();
}

// Table II's counts of the open set and the histogram of Q over its robust grasps
void ParametersPanel::grasp_set_table(StudioApp& app) {
  if (!app.session.doc.data.database) return;
  const auto& db = *app.session.doc.data.database;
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

}  // namespace pinch::studio
