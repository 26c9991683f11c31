// The studio's Skeleton panel, its status line and the words shown when a view's filter shows nothing.
#include <imgui.h>

#include <cmath>

#include "commands.h"
#include "pinch/grasp/diagnosis.h"
#include "studio_app.h"

namespace pinch::studio {

void SkeletonPanel::draw(StudioApp& app) {
  Session& session = app.session;
  Document& doc = session.doc;
  ImGui::SetNextWindowPos(ImVec2(8, 366), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(kLeftPanelsRight - 16, 200), ImGuiCond_FirstUseEver);
  ImGui::Begin("Skeleton");
  const auto& sk = doc.editor.skeleton();
  ImGui::Text("%zu nodes, %zu segments, %.1f mm", sk.nodes.size(), sk.segments.size(), sk.total_length());
  if (session.suggesting()) {
    if (ImGui::Button("Cancel the suggestion")) session.suggestion().cancel();
    ImGui::SameLine();
    ImGui::TextUnformatted(session.suggestion().stage());
  } else {
    ImGui::BeginDisabled(!find_command("suggest")->enabled(app));
    if (ImGui::Button(with_shortcut("suggest").c_str())) session.suggest_skeleton();
    ImGui::EndDisabled();
  }
  if (doc.editor.active() >= 0) {
    Eigen::Vector3f p = sk.nodes[doc.editor.active()].cast<float>();
    ImGui::Text("node %d (mm, part frame)", doc.editor.active());
    if (ImGui::InputFloat3("##node", p.data(), "%.2f", ImGuiInputTextFlags_EnterReturnsTrue))
      doc.editor.move_node(doc.editor.active(), p.cast<double>(), true);
    if (ImGui::Button(with_shortcut("delete-node").c_str())) find_command("delete-node")->run(app);
  }
  for (std::size_t i = 0; i < sk.segments.size(); ++i) {
    const int n = static_cast<int>(std::floor(sk.length(static_cast<int>(i)) / doc.params.delta_d)) + 1;
    ImGui::Text("s%zu: %d-%d  %.1f mm  %d positions", i, sk.segments[i][0], sk.segments[i][1], sk.length(static_cast<int>(i)), n);
  }
  ImGui::End();
}

namespace {
std::string empty_view_reason(const Session& session) {
  const Document& doc = session.doc;
  if (!doc.data.database || session.show_pile) return "";
  const auto& db = *doc.data.database;
  const auto& sc = db.scores;
  using render::GlyphFilter;
  const GlyphFilter filter = session.scene.filter;
  if (filter == GlyphFilter::kRobust || filter == GlyphFilter::kTop) return grasp::explain_no_robust(db, doc.params.rho);
  if (filter == GlyphFilter::kStable && sc.present() && sc.count(core::GraspScores::kStable) == 0)
    return "0 stable: no grasp has q > 0";
  if (filter == GlyphFilter::kFeasible && db.feasible() == 0) return "0 feasible: every sample collides or is too wide";
  return "";
}
}  // namespace

void StatusLine::draw(StudioApp& app) {
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(ImVec2(vp->Pos.x, vp->Pos.y + vp->Size.y - 24));
  ImGui::SetNextWindowSize(ImVec2(vp->Size.x, 24));
  ImGui::Begin("status", nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoInputs | ImGuiWindowFlags_NoSavedSettings);
  ImGui::TextUnformatted(app.session.status.text.c_str());
  ImGui::End();
  const std::string why = empty_view_reason(app.session);
  if (why.empty()) return;
  // in words, in the middle of the free viewport, so that an empty view is never a silent one
  const ImVec2 size = ImGui::CalcTextSize(why.c_str());
  const ImVec2 at(vp->Pos.x + 0.5f * (vp->Size.x - size.x), vp->Pos.y + 0.5f * vp->Size.y);
  ImDrawList* dl = ImGui::GetForegroundDrawList();
  dl->AddRectFilled(ImVec2(at.x - 8, at.y - 6), ImVec2(at.x + size.x + 8, at.y + size.y + 6), IM_COL32(255, 250, 235, 230), 4.0f);
  dl->AddText(at, IM_COL32(90, 40, 20, 255), why.c_str());
}

}  // namespace pinch::studio
