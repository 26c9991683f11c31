// pinch-studio's frame: viewport interaction, inspection and {N}, the draw list and the kept scene image.
#include "studio_app.h"
#include "commands.h"

#include <imgui.h>
#include <backends/imgui_impl_opengl3.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "pinch/grasp/select.h"
#include "pinch/core/atomic_file.h"
#include "pinch/io/json_files.h"
#include "pinch/render/colour_map.h"

namespace pinch::studio {

StudioApp::StudioApp(render::GlContext& context, int width, int height)
    : context_(context), renderer_(context), width_(width), height_(height) {
  scene.part_alpha = 0.35;
  scene.legend = true;
  std::ifstream in(std::filesystem::path(state_dir()) / "recent.txt");
  for (std::string line; std::getline(in, line) && recent.size() < 8;)
    if (!line.empty()) recent.push_back(line);
}

StudioApp::~StudioApp() = default;

void StudioApp::fit_view(const std::vector<Eigen::Isometry3d>& poses) {
  if (!doc.data.part) return;
  // at most about 4,000 points of the part's surface at each pose
  const auto& v = doc.data.part->mesh.vertices;
  const std::size_t stride = std::max<std::size_t>(1, v.size() * poses.size() / 4000);
  std::vector<Eigen::Vector3d> points;
  for (std::size_t i = 0; i < v.size() * poses.size(); i += stride) points.push_back(poses[i / v.size()] * v[i % v.size()]);
  camera.fit_into(points, width_, height_, free_viewport());
}

Eigen::AlignedBox2d StudioApp::free_viewport() const {
  // the area the default panels leave: the parameter and skeleton panels on the left, the inspector on the right,
  // the menu bar and the status line; a window too narrow for that uses its whole width
  Eigen::AlignedBox2d free(Eigen::Vector2d(kLeftPanelsRight, kMenuHeight),
                           Eigen::Vector2d(width_ - kRightPanelWidth - 16, height_ - kStatusHeight));
  if (free.sizes().x() < 0.4 * width_) free = Eigen::AlignedBox2d(Eigen::Vector2d(0, kMenuHeight), Eigen::Vector2d(width_, height_ - kStatusHeight));
  return free;
}

void StudioApp::set_view(render::ViewDirection view) {
  camera.standard(view);
  if (doc.data.part) {
    fit_view({Eigen::Isometry3d::Identity()});
  }
}

Eigen::Vector2d StudioApp::project(const Eigen::Vector3d& world) const {
  render::DrawList l;
  l.camera = camera.camera();
  return render::Renderer::project(l, world, width_, height_);
}

int StudioApp::node_under(double x, double y) const {
  const auto& nodes = doc.editor.skeleton().nodes;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const Eigen::Vector2d p = render::Renderer::project(list_, nodes[i], width_, height_);
    if ((p - Eigen::Vector2d(x, y)).norm() < 8.0) return static_cast<int>(i);
  }
  return -1;
}

void StudioApp::inspect_at(double x, double y) {
  if (!doc.data.database) return;
  const auto& db = *doc.data.database;
  long best = -1;
  double bd = 10.0;
  const std::vector<bool> shown = render::shown_samples(db, scene.filter, scene.top_percent);  // the scene's rule
  for (std::size_t i = 0; i < db.samples.size(); ++i) {
    if (!shown[i]) continue;
    const double d = (project(db.samples[i].pose.translation()) - Eigen::Vector2d(x, y)).norm();
    if (d < bd) bd = d, best = static_cast<long>(i);
  }
  scene.inspect = best;
  dirty_ = true;
}

void StudioApp::inspect_best() {
  if (!doc.data.database || !doc.data.database->scores.present()) return;
  // by Q; when nothing is robust (Q = 0 everywhere), by stability q
  const auto& sc = doc.data.database->scores;
  const auto& v = *std::max_element(sc.Q.begin(), sc.Q.end()) > 0 ? sc.Q : sc.q;
  scene.inspect = static_cast<long>(std::max_element(v.begin(), v.end()) - v.begin());
  dirty_ = true;
}

bool StudioApp::add_nominal() {
  if (!doc.data.database || scene.inspect < 0) return status.error("inspect a grasp first"), false;
  const Eigen::Isometry3d& T = doc.data.database->samples[scene.inspect].pose;
  doc.edit([&] {
    doc.nominal.push_back({"N" + std::to_string(doc.nominal.size() + 1), T.translation(), T.linear().col(2), T.linear().col(0)});
  });
  status.info("nominal grasp " + doc.nominal.back().name + " = sample " + std::to_string(scene.inspect));
  return true;
}

void StudioApp::click_viewport(double x, double y) {
  if (!doc.data.part) return;
  if (mode == Mode::kInspect) return inspect_at(x, y);
  const int node = node_under(x, y);
  if (node >= 0) return doc.editor.click_node(node);
  const auto [o, d] = camera.ray(x, y, width_, height_);
  if (const auto p = chord_midpoint(doc.data.part->mesh, o, d)) doc.editor.add_node(*p);
  else doc.editor.end_chain();  // a click beside the part ends the chain
}

void StudioApp::rebuild() {
  doc.data.skeleton = doc.editor.skeleton();
  try {
    if (show_pile && pile_) {
      // the pile view: the same scene layers `pinch render --pile --pile-grasps` draws
      render::SceneData pd;
      pd.part = doc.data.part;
      pd.pile = pile_->pile;
      pd.pile_selection = pile_->top;
      pd.pile_options = pile_->shown;
      pd.gripper = doc.gripper;
      const bool picking = pick_ && pick_frame_ < pick_->result.frames.size();
      if (picking) {
        // a pick being played: the parts and the gripper's solids where the frame has them, the open gripper not
        const bin_picking::PickFrame& f = pick_->result.frames[pick_frame_];
        pd.pile->poses = f.parts;
        pd.gripper_solids = f.gripper;
        pd.pile_options->first_gripper.reset();
      }
      render::Scene ps = scene;
      ps.inspect = -1;
      if (picking || !sensed_draw_list(list_)) list_ = render::build_draw_list(ps, pd);
      if (picking) {
        const bin_picking::PickFrame& f = pick_->result.frames[pick_frame_];
        char text[96];
        const bool last = pick_frame_ + 1 == pick_->result.frames.size();
        std::snprintf(text, sizeof text, "t = %.2f s%s%s", f.time, last ? "  " : "", last ? std::string(bin_picking::name(pick_->result.outcome)).c_str() : "");
        const Eigen::AlignedBox2d free = free_viewport();
        list_.overlay.text(float(free.min().x() + 16), float(free.min().y() + 16), text, render::colours::kInk, 2.0f);
      }
    } else {
      doc.data.gripper = doc.gripper;  // the inspected grasp's gripper: the panel's, box or described
      list_ = render::build_draw_list(scene, doc.data);
    }
  } catch (const std::exception& e) {
    status.error(e.what());
  }
  moving_list_.reset();
  built_revision_ = doc.editor.revision();
  dirty_ = false;
}

// the skeleton and the session's settings, each written when it changed since the last autosave
void StudioApp::autosave() {
  if (doc.data.part && doc.editor.revision() != autosaved_revision_) {
    try {
      std::filesystem::create_directories(std::filesystem::path(autosave_path()).parent_path());
      core::Skeleton s = doc.editor.skeleton();
      s.part_file = doc.data.part->file, s.part_sha256 = doc.data.part->sha256;
      io::write_skeleton(autosave_path(), s);  // written to a temporary file, then renamed
    } catch (const std::exception& e) {
      status.error(std::string("autosave: ") + e.what());
    }
    autosaved_revision_ = doc.editor.revision();
  }
  // the session's settings whenever they changed (a few kB of JSON compared each frame; the grasp set is not
  // autosaved: it is regenerated from them)
  if (doc.data.part) {
    std::string now = doc.session_json(scene).dump();
    if (now != autosaved_session_) {
      try {
        core::write_file_atomically(session_autosave_path(), now + "\n");
        autosaved_session_ = std::move(now);
      } catch (const std::exception& e) {
        status.error(std::string("autosave: ") + e.what());
      }
    }
  }
}

// viewport clicks and drags: nodes placed and moved, glyphs inspected, the camera orbited, panned and zoomed
void StudioApp::handle_mouse() {
  ImGuiIO& io = ImGui::GetIO();
  if (io.WantCaptureMouse) return;
  // Shift + left-drag on a node moves it, kept inside the part at the chord middle under the cursor
  if (io.KeyShift && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
    drag_node_ = node_under(io.MousePos.x, io.MousePos.y);
    drag_started_ = false;
  } else if (ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
    click_viewport(io.MousePos.x, io.MousePos.y);
  }
  if (drag_node_ >= 0 && ImGui::IsMouseDown(ImGuiMouseButton_Left) && (io.MouseDelta.x != 0 || io.MouseDelta.y != 0) && doc.data.part) {
    const auto [o, d] = camera.ray(io.MousePos.x, io.MousePos.y, width_, height_);
    if (const auto p = chord_midpoint(doc.data.part->mesh, o, d)) {
      doc.editor.move_node(drag_node_, *p, !drag_started_);
      drag_started_ = true;
    }
  }
  if (!ImGui::IsMouseDown(ImGuiMouseButton_Left)) drag_node_ = -1;
  // inspect mode: hovering over a glyph inspects it
  if (mode == Mode::kInspect && (io.MouseDelta.x != 0 || io.MouseDelta.y != 0) && doc.data.database) {
    const long before = scene.inspect;
    inspect_at(io.MousePos.x, io.MousePos.y);
    if (scene.inspect < 0) scene.inspect = before;
    dirty_ = scene.inspect != before || dirty_;
  }
  if (ImGui::IsMouseDragging(ImGuiMouseButton_Right)) camera.orbit(io.MouseDelta.x, io.MouseDelta.y);
  if (ImGui::IsMouseDragging(ImGuiMouseButton_Middle)) camera.pan(io.MouseDelta.x, io.MouseDelta.y, height_);
  if (io.MouseWheel != 0) camera.zoom(io.MouseWheel);
}

void StudioApp::ui_quit_prompt() {
  if (quit_prompt_) {
    ImGui::OpenPopup("Unsaved changes");
    quit_prompt_ = false;
  }
  if (ImGui::BeginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::Text("The skeleton has changes that are not saved (the autosave keeps them).");
    if (ImGui::Button("Save skeleton and quit")) { if (save_skeleton(save_path_)) quit = true; ImGui::CloseCurrentPopup(); }
    ImGui::SameLine();
    if (ImGui::Button("Quit")) { quit = true; ImGui::CloseCurrentPopup(); }
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }
}

// the scene: thinned and fast while the view moves, the kept full-quality image at rest
void StudioApp::draw_scene(bool rebuilt) {
  const render::Camera view = camera.camera();
  const bool moving = last_camera_ && (view.eye != last_camera_->eye || view.target != last_camera_->target ||
                                       view.up != last_camera_->up || view.fov_deg != last_camera_->fov_deg);
  last_camera_ = view;
  list_.camera = view;  // node picking projects through it
  render::DrawList* shown = &list_;
  if (moving && list_.glyph_lines.points.size() / 4 > render::kGlyphsWhileMoving) {
    if (!moving_list_) moving_list_ = render::thin_glyphs(list_, render::kGlyphsWhileMoving);
    shown = &*moving_list_;
  }
  shown->camera = view;
  drawn_glyphs_ = shown->glyph_lines.points.size() / 4;
  if (moving) {
    // straight to the window, without multisampling and shadows: a moving view is drawn anew every frame, and the
    // kept image's extra pass and copy would only add to it; the first frame at rest draws the full image
    renderer_.draw(*shown, render::Renderer::Quality::kFast);
    kept_fresh_ = false;
  } else {
    // at rest the scene is drawn again only when it changed; otherwise its kept image is copied and only the UI
    // is drawn over it
    renderer_.draw_kept(*shown, rebuilt || !kept_fresh_ || shown != last_shown_);
    kept_fresh_ = true;
  }
  last_shown_ = shown;
}

void StudioApp::frame() {
  poll_worker();
  poll_pile();
  poll_pick();
  poll_sensing();
  advance_pick(ImGui::GetIO().DeltaTime);
  poll_suggestion();
  autosave();
  handle_mouse();
  if (!ImGui::GetIO().WantCaptureKeyboard) run_pressed_shortcuts(*this);
  ui_menu();
  ui_panels();
  ui_empty_view();
  ui_file_browser();
  ui_quit_prompt();
  const bool rebuilt = dirty_ || built_revision_ != doc.editor.revision();
  if (rebuilt) rebuild();
  draw_scene(rebuilt);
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
