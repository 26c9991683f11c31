// The studio's part line (size, units one click away, repairs) and the words shown when a view's filter shows nothing.
#include <imgui.h>

#include "pinch/grasp/diagnosis.h"
#include "studio_app.h"

namespace pinch::studio {

void StudioApp::ui_part_line() {
  if (!doc.data.part) {
    ImGui::TextUnformatted("no part: File > Open part (Ctrl+O)");
    return;
  }
  const geom::Part& p = *doc.data.part;
  const Eigen::Vector3d s = p.report.bounds.size();
  ImGui::Text("%.4g x %.4g x %.4g mm", s.x(), s.y(), s.z());
  // the unit is one click: the part is read again in the one chosen
  for (const char* u : {"mm", "m", "in"}) {
    ImGui::SameLine();
    const bool current = std::string(io::units_name(p.units)) == u;
    if (current) ImGui::PushStyleColor(ImGuiCol_Button, ImGui::GetStyleColorVec4(ImGuiCol_ButtonActive));
    if (ImGui::SmallButton(u) && !current) open_part(p.file, u);
    if (current) ImGui::PopStyleColor();
  }
  ImGui::SameLine();
  ImGui::TextUnformatted(p.units_guessed ? "(guessed)" : "");
  const auto repairs = p.repair.lines();
  ImGui::TextDisabled("%s", !p.repair.enabled ? "repair off" : repairs.empty() ? "no repair needed"
                                                                : (std::to_string(repairs.size()) + " kinds of repair (hover)").c_str());
  if (!repairs.empty() && ImGui::IsItemHovered()) {
    ImGui::BeginTooltip();
    for (const auto& l : repairs) ImGui::TextUnformatted(l.c_str());
    ImGui::EndTooltip();
  }
}

std::string StudioApp::empty_view_reason() const {
  if (!doc.data.database || show_pile) return "";
  const auto& db = *doc.data.database;
  const auto& sc = db.scores;
  using render::GlyphFilter;
  if (scene.filter == GlyphFilter::kRobust || scene.filter == GlyphFilter::kTop) return grasp::explain_no_robust(db, doc.params.rho);
  if (scene.filter == GlyphFilter::kStable && sc.present() && sc.count(core::GraspScores::kStable) == 0)
    return "0 stable: no grasp has q > 0";
  if (scene.filter == GlyphFilter::kFeasible && db.feasible() == 0) return "0 feasible: every sample collides or is too wide";
  return "";
}

void StudioApp::ui_empty_view() {
  const std::string why = empty_view_reason();
  if (why.empty()) return;
  // in words, in the middle of the free viewport, so that an empty view is never a silent one
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  const ImVec2 size = ImGui::CalcTextSize(why.c_str());
  const ImVec2 at(vp->Pos.x + 0.5f * (vp->Size.x - size.x), vp->Pos.y + 0.5f * vp->Size.y);
  ImDrawList* dl = ImGui::GetForegroundDrawList();
  dl->AddRectFilled(ImVec2(at.x - 8, at.y - 6), ImVec2(at.x + size.x + 8, at.y + size.y + 6), IM_COL32(255, 250, 235, 230), 4.0f);
  dl->AddText(at, IM_COL32(90, 40, 20, 255), why.c_str());
}

}  // namespace pinch::studio
