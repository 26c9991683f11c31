// The studio's state and UI: one ImGui frame at a time over the 3-D viewport, the same in a window and headless.
// Defined in studio_app.cpp (the frame and viewport), studio_files.cpp, studio_jobs.cpp and studio_panels.cpp.
#pragma once
#include <optional>
#include <string>

#include <chrono>
#include <future>

#include <nlohmann/json.hpp>

#include "generation_worker.h"
#include "job.h"
#include "pinch/bin_picking/pick.h"
#include "pinch/bin_picking/evaluate.h"
#include "pinch/geom/skeleton_suggestion.h"
#include "pinch/io/nominal_file.h"
#include "orbit_camera.h"
#include "pinch/render/renderer.h"
#include "pinch/render/scene.h"
#include "document.h"
#include "session_file.h"
#include "skeleton_editor.h"
#include "status.h"
#include "studio_sensed.h"

namespace pinch::studio {

/// The default panel layout (pixels): one source for where the panels open and for the free viewport Fit frames.
constexpr float kMenuHeight = 28, kStatusHeight = 28, kLeftPanelsRight = 316, kRightPanelWidth = 320;

class StudioApp {
 public:
  StudioApp(render::GlContext& context, int width, int height);
  ~StudioApp();
  /// Opening files: errors go to the status line, never out of the program.
  bool open_part(const std::string& path, const std::string& units = "auto");
  bool open_skeleton(const std::string& path);
  /// A Pinch gripper file (box or described): the gripper of the next generation, as one undoable step.
  bool open_gripper(const std::string& path);
  /// Back to the box gripper (the default's dimensions) as one undoable step.
  void use_box_gripper();
  bool save_skeleton(const std::string& path);
  void generate();
  /// "Suggest a skeleton" (CGAL mean-curvature flow) on a worker; it replaces the skeleton as one undoable step.
  void suggest_skeleton();
  void wait_for_suggestion();
  void wait_for_generation() { worker_.wait(); poll_worker(); }
  /// A standard view direction, or kCamera: the current one; either way fitted to the part.
  void set_view(render::ViewDirection view);
  /// A click in the viewport (pixels from the top left): places a node, or picks an existing one.
  void click_viewport(double x, double y);
  /// Draws one frame: the scene, then the UI (ImGui::NewFrame must have been called by the host).
  void frame();
  void resize(int width, int height) { width_ = width, height_ = height; }
  /// The view options changed: rebuild the draw list before the next frame.
  void touch() { dirty_ = true; }
  /// Session: part, skeleton, gripper, parameters, view options, nominal grasps and the generated set (written
  /// beside it as PATH.h5). Atomic; errors go to the status line.
  bool save_session(const std::string& path);
  bool load_session(const std::string& path);
  /// Changes since the skeleton or session was last saved (the quit prompt asks about them).
  bool unsaved() const { return doc.editor.revision() != saved_revision_; }
  /// The framebuffer with the UI, after ImGui has drawn into it.
  render::Image screenshot() const { return renderer_.read_pixels(); }
  /// Blocks until the frame is drawn (a window's swap does this; headless timing needs it).
  void finish() const { renderer_.finish(); }
  /// Where a world point shows in the viewport, pixels from the top left.
  Eigen::Vector2d project(const Eigen::Vector3d& world) const;
  bool generating() const { return worker_.running(); }
  bool suggesting() const { return suggest_job_.running(); }
  void open_file_browser() { browser_open_ = true, browser_grippers_ = false; }
  void open_gripper_browser() { browser_open_ = true, browser_grippers_ = true; }
  /// The paths the File menu's fields hold: where its load and save commands read and write.
  const char* skeleton_file() const { return save_path_; }
  const char* session_file() const { return session_path_; }

  /// What a left click in the viewport does.
  enum class Mode { kSkeleton, kInspect };
  Mode mode = Mode::kSkeleton;
  /// Line glyphs the last frame drew: all of them while the view rests, at most render::kGlyphsWhileMoving while
  /// it moves.
  std::size_t drawn_glyphs() const { return drawn_glyphs_; }
  /// Inspect mode: the shown glyph nearest the click (within 10 px), or nothing.
  void inspect_at(double x, double y);
  void inspect_best();
  /// The inspected grasp joins the nominal grasps {N}.
  bool add_nominal();
  bool save_nominal(const std::string& path);

  /// Piles: simulated on a worker thread, then rated with {G} (top 10 % of the generated set) and {N}.
  void make_pile(unsigned seed);
  void wait_for_pile();
  bool show_pile = false;
  unsigned pile_seed = 1;
  /// `shown`: the pile rated with `top` as its view draws it, computed once in the job, not per view change.
  struct PileResult {
    core::Pile pile;
    int valid_g = 0, valid_n = 0;
    std::size_t g = 0, n = 0;
    io::GraspSelection top;
    core::PileOptions shown;
    int best_part = -1;                 ///< the first option, or -1
    Eigen::Isometry3d best_grasp;       ///< its best free grasp: world_T_gripper
  };

  /// Picks (beyond the paper): the pile's best option picked in `pick_engine` (Bullet or MuJoCo) on a worker thread,
  /// then played back in the pile view: the approach, the fingers closing, the lift and the hold, with the outcome
  /// and its reason.
  void pick_best();
  bin_picking::PickEngine pick_engine = bin_picking::PickEngine::kBullet;
  void wait_for_pick();
  struct PickPlayback {
    bin_picking::PickResult result;
    int part = -1;
    bin_picking::PickSpec spec;
  };
  const std::optional<PickPlayback>& pick() const { return pick_; }
  /// The frame shown: the last one at or before `time` (s, the pick's clock; the approach is negative).
  void show_pick_at(double time);
  std::size_t pick_frame() const { return pick_frame_; }

  /// Sensed piles (beyond the paper): the pile seen by the panel's depth camera with its noise on a worker thread;
  /// the pile view then shows the estimates over the true parts, or the cloud.
  void sense_pile();
  void wait_for_sensing();
  SensedPanel sensed_panel;
  const std::optional<SensedResult>& sensed() const { return sensed_; }
  bool pick_playing = false;
  /// The outcome in words: what happened, the figures that decided it and their tolerances.
  std::string pick_summary() const;

  Document doc;                 ///< part, skeleton, gripper, parameters, {N}, grasp set: what a session saves
  render::Scene scene;          ///< view options, exactly what `pinch render` takes
  OrbitCamera camera;
  /// What the last action said; the script checks its kind, not its words.
  Status status{Status::Kind::kInfo, "open a part: File > Open, or pinch-studio PART"};
  std::string skeleton_path = "skeleton.json";
  bool quit = false;
  /// Set when the window asks to close: quits at once if nothing is unsaved, else asks.
  void request_quit();
  /// Where the skeleton is autosaved after every change: $PINCH_STATE_DIR, else ~/.local/state/pinch, one file per
  /// part content hash, so a killed studio loses nothing and reopening the part recovers it.
  std::string autosave_path() const;
  /// The session's settings (gripper, parameters, nominal grasps, view) are autosaved beside it whenever they
  /// change; reopening the part restores them.
  std::string session_autosave_path() const;
  /// The last parts opened, newest first (kept in the same state folder).
  std::vector<std::string> recent;

 private:
  void apply_session_view(const render::Scene& view);  ///< its display fields only
  std::string autosaved_session_;
  void rebuild();
  void autosave();
  void handle_mouse();
  void ui_quit_prompt();
  void draw_scene(bool rebuilt);
  void poll_worker();
  void ui_menu();
  void track_edit();  ///< after a settings widget: its use from grab to release is one undo step
  // one function a panel (studio_panels.cpp): ui_panels calls them
  void ui_parameters();         ///< the Parameters window: part line, Generate, parameters, gripper, view
  void ui_parameter_widgets();  ///< the parameter table's widgets, ρ and the gripper's dimensions
  void ui_view_options();       ///< filter, colour, Table II and the histogram of Q, opacity, wireframe
  void ui_skeleton();           ///< the Skeleton window
  void ui_status();             ///< the status line
  void ui_panels();
  int node_under(double x, double y) const;
  render::GlContext& context_;
  render::Renderer renderer_;
  render::DrawList list_;
  std::optional<render::DrawList> moving_list_;  ///< list_ with its line glyphs thinned, drawn while the view moves
  std::optional<render::Camera> last_camera_;     ///< the previous frame's: a different one means the view moves
  std::size_t drawn_glyphs_ = 0;
  const render::DrawList* last_shown_ = nullptr;  ///< the list the last frame drew
  bool kept_fresh_ = false;                       ///< the renderer's kept image shows last_shown_ as it is
  int width_, height_;
  int built_revision_ = -1;
  int autosaved_revision_ = -1;
  int saved_revision_ = 0;
  bool quit_prompt_ = false;
  char session_path_[512] = "session.pinch.json";
  std::string state_dir() const;
  void remember(const std::string& part);
  void ui_file_browser();
  bool browser_open_ = false;
  bool browser_grippers_ = false;          ///< the browser lists Pinch gripper files (.json) instead of parts
  std::vector<std::string> gripper_files_;  ///< the gripper files opened this session: the panel switches between them
  int drag_node_ = -1;
  bool drag_started_ = false;
  std::string browser_dir_ = ".";
  bool dirty_ = true;
  GenerationWorker worker_;
  std::optional<core::GraspSet> previous_database_;  ///< the set shown before a running generation
  io::GraspSelection preview_;                      ///< glyphs streamed from the running generation
  std::size_t preview_version_ = 0;
  std::chrono::steady_clock::time_point preview_shown_{};
  char open_path_[512] = "";
  char save_path_[512] = "skeleton.json";
  char nominal_path_[512] = "nominal.json";
  void poll_pile();
  void ui_inspector();
  /// Frames the part at each of `poses` (world_T_part) inside the free viewport, in the camera's direction.
  void fit_view(const std::vector<Eigen::Isometry3d>& poses);
  Eigen::AlignedBox2d free_viewport() const;
  void ui_part_line();    ///< size in mm, units (one click to change), repairs
  void ui_empty_view();   ///< why the view is empty, in words
  std::string empty_view_reason() const;
  Job<PileResult> pile_job_;
  Job<PickPlayback> pick_job_;
  std::optional<PickPlayback> pick_;
  std::size_t pick_frame_ = 0;
  double pick_time_ = 0.0;
  void poll_pick();
  void advance_pick(double seconds);  ///< while playing: the clock moves on by the frame's time
  void ui_pick();                     ///< the pick's controls in the pile panel
  Job<SensedResult> sense_job_;
  std::optional<SensedResult> sensed_;
  void poll_sensing();
  void ui_sensed();                   ///< the depth camera's controls in the pile panel
  std::string sensed_summary() const;
  bool sensed_draw_list(render::DrawList& list) const;  ///< false: the pile view as it is
  Job<geom::SkeletonSuggestion> suggest_job_;
  void poll_suggestion();
  std::optional<PileResult> pile_;
};

/// One headless frame at w x h: ImGui input as the caller left it in ImGui::GetIO(), then the UI and the scene drawn
/// into the current (OSMesa) framebuffer through the OpenGL 3 backend. The script runner and the benchmarks use it.
void headless_frame(StudioApp& app, int w, int h);

}  // namespace pinch::studio
