// pinch-studio's frame: the session's jobs, the viewport's mouse (nodes, inspection, camera), panels, the scene.
#include "studio_app.h"

#include <imgui.h>
#include <backends/imgui_impl_opengl3.h>

#include "commands.h"
#include "pinch/grasp/select.h"

namespace pinch::studio {

StudioApp::StudioApp(render::GlContext& context, int width, int height) : viewport(context, width, height) {
  session.on_fit = [this](const FitRequest& request) { viewport.fit(session.doc, request); };
}

void StudioApp::set_view(render::ViewDirection view) { viewport.fit(session.doc, {view, {Eigen::Isometry3d::Identity()}}); }

void StudioApp::inspect_at(double x, double y) {
  const Document& doc = session.doc;
  if (!doc.data.database) return;
  const auto& db = *doc.data.database;
  long best = -1;
  double bd = 10.0;
  const std::vector<bool> shown = render::shown_samples(db, session.scene.filter, session.scene.top_percent);  // the scene's rule
  for (std::size_t i = 0; i < db.samples.size(); ++i) {
    if (!shown[i]) continue;
    const double d = (viewport.project(db.samples[i].pose.translation()) - Eigen::Vector2d(x, y)).norm();
    if (d < bd) bd = d, best = static_cast<long>(i);
  }
  session.scene.inspect = best;
  session.touch();
}

void StudioApp::click_viewport(double x, double y) {
  Document& doc = session.doc;
  if (!doc.data.part) return;
  if (mode == Mode::kInspect) return inspect_at(x, y);
  const int node = viewport.node_under(doc.editor.skeleton().nodes, x, y);
  if (node >= 0) return doc.editor.click_node(node);
  const auto [o, d] = viewport.ray(x, y);
  if (const auto p = chord_midpoint(doc.data.part->mesh, o, d)) doc.editor.add_node(*p);
  else doc.editor.end_chain();  // a click beside the part ends the chain
}

// viewport clicks and drags: nodes placed and moved, glyphs inspected, the camera orbited, panned and zoomed
void StudioApp::handle_mouse() {
  ImGuiIO& io = ImGui::GetIO();
  if (io.WantCaptureMouse) return;
  Document& doc = session.doc;
  // Shift + left-drag on a node moves it, kept inside the part at the chord middle under the cursor
  if (io.KeyShift && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
    drag_node_ = viewport.node_under(doc.editor.skeleton().nodes, io.MousePos.x, io.MousePos.y);
    drag_started_ = false;
  } else if (ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
    click_viewport(io.MousePos.x, io.MousePos.y);
  }
  if (drag_node_ >= 0 && ImGui::IsMouseDown(ImGuiMouseButton_Left) && (io.MouseDelta.x != 0 || io.MouseDelta.y != 0) && doc.data.part) {
    const auto [o, d] = viewport.ray(io.MousePos.x, io.MousePos.y);
    if (const auto p = chord_midpoint(doc.data.part->mesh, o, d)) {
      doc.editor.move_node(drag_node_, *p, !drag_started_);
      drag_started_ = true;
    }
  }
  if (!ImGui::IsMouseDown(ImGuiMouseButton_Left)) drag_node_ = -1;
  // inspect mode: hovering over a glyph inspects it
  if (mode == Mode::kInspect && (io.MouseDelta.x != 0 || io.MouseDelta.y != 0) && doc.data.database) {
    const long before = session.scene.inspect;
    inspect_at(io.MousePos.x, io.MousePos.y);
    if (session.scene.inspect < 0) session.scene.inspect = before;
  }
  if (ImGui::IsMouseDragging(ImGuiMouseButton_Right)) viewport.camera.orbit(io.MouseDelta.x, io.MouseDelta.y);
  if (ImGui::IsMouseDragging(ImGuiMouseButton_Middle)) viewport.camera.pan(io.MouseDelta.x, io.MouseDelta.y, viewport.height());
  if (io.MouseWheel != 0) viewport.camera.zoom(io.MouseWheel);
}

void StudioApp::request_quit() {
  if (session.unsaved()) quit_prompt_ = true;
  else quit = true;
}

void StudioApp::quit_prompt() {
  if (quit_prompt_) {
    ImGui::OpenPopup("Unsaved changes");
    quit_prompt_ = false;
  }
  if (ImGui::BeginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::Text("The skeleton has changes that are not saved (the autosave keeps them).");
    if (ImGui::Button("Save skeleton and quit")) { if (session.save_skeleton(menu.skeleton_path)) quit = true; ImGui::CloseCurrentPopup(); }
    ImGui::SameLine();
    if (ImGui::Button("Quit")) { quit = true; ImGui::CloseCurrentPopup(); }
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }
}

void StudioApp::frame() {
  session.poll();
  session.advance_pick(ImGui::GetIO().DeltaTime);
  session.autosave();
  handle_mouse();
  if (!ImGui::GetIO().WantCaptureKeyboard) run_pressed_shortcuts(*this);
  menu.draw(*this);
  inspector.draw(*this);
  parameters.draw(*this);
  skeleton.draw(*this);
  status_line.draw(*this);
  browser.draw(*this);
  quit_prompt();
  viewport.draw(session);
}

void headless_frame(StudioApp& app, int w, int h) {
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(float(w), float(h));
  io.DeltaTime = 1.0f / 60.0f;
  ImGui_ImplOpenGL3_NewFrame();
  ImGui::NewFrame();
  app.frame();
  ImGui::Render();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

}  // namespace pinch::studio
