// The studio's session: the document, the view options it saves, and every job over them (generation, a skeleton
// suggestion, piles, picks, sensing). No ImGui: the studio's panels, its script and the tests all drive it.
#pragma once
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "document.h"
#include "generation_job.h"
#include "job.h"
#include "pinch/bin_picking/pick.h"
#include "pinch/geom/skeleton_suggestion.h"
#include "pinch/render/scene.h"
#include "pinch/sensing/sensed_pile.h"
#include "status.h"

namespace pinch::studio {

/// A pile simulated and rated with {G} (top 10 % of the generated set) and {N}. `shown`: the pile rated with `top`
/// as its view draws it, computed once in the job, not per view change.
struct PileResult {
  core::Pile pile;
  int valid_g = 0, valid_n = 0;
  std::size_t g = 0, n = 0;
  io::GraspSelection top;
  core::PileOptions shown;
  int best_part = -1;            ///< the first option, or -1
  Eigen::Isometry3d best_grasp;  ///< its best free grasp: world_T_gripper
};

/// The pile's best option picked in one engine, with the frames it recorded for playback.
struct PickPlayback {
  bin_picking::PickResult result;
  int part = -1;
  bin_picking::PickSpec spec;
};

struct SensedResult {
  sensing::SensedPile sensed;
  std::vector<Eigen::Vector3d> cloud;  ///< the conditioned frame's points, world frame
};

/// What the pile view shows of a sensed pile.
enum class SensedShow { kTruth, kEstimates, kCloud };

/// A request to frame the part: at each of `poses` (world_T_part), from `direction` if given, else from the
/// camera's. The viewport carries it out; a session without one ignores it.
struct FitRequest {
  std::optional<render::ViewDirection> direction;
  std::vector<Eigen::Isometry3d> poses;
};

class Session {
 public:
  Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  Document doc;        ///< part, skeleton, gripper, parameters, {N}, grasp set: what a session saves
  render::Scene scene; ///< view options, exactly what `pinch render` takes
  /// What the last action said; the script checks its kind, not its words.
  Status status{Status::Kind::kInfo, "open a part: File > Open, or pinch-studio PART"};
  std::string skeleton_path = "skeleton.json";
  /// The last parts opened, newest first (kept in the state folder).
  std::vector<std::string> recent;
  /// The gripper files opened this session: the parameters panel switches between them.
  std::vector<std::string> gripper_files;
  std::function<void(const FitRequest&)> on_fit;

  // files (session_files.cpp): errors go to the status line, never out of the program
  bool open_part(const std::string& path, const std::string& units = "auto");
  bool open_skeleton(const std::string& path);
  /// A Pinch gripper file (box or described): the gripper of the next generation, as one undoable step.
  bool open_gripper(const std::string& path);
  /// Back to the box gripper (the default's dimensions) as one undoable step.
  void use_box_gripper();
  bool save_skeleton(const std::string& path);
  bool save_nominal(const std::string& path);
  /// Part, skeleton, gripper, parameters, view options, nominal grasps and the generated set (written beside it as
  /// PATH.h5). Atomic.
  bool save_session(const std::string& path);
  bool load_session(const std::string& path);
  /// Changes since the skeleton or session was last saved (the quit prompt asks about them).
  bool unsaved() const { return doc.editor.revision() != saved_revision_; }
  /// Where the skeleton is autosaved after every change: $PINCH_STATE_DIR, else ~/.local/state/pinch, one file per
  /// part content hash, so a killed studio loses nothing and reopening the part recovers it.
  std::string autosave_path() const;
  /// The session's settings (gripper, parameters, nominal grasps, view) are autosaved beside it whenever they
  /// change; reopening the part restores them.
  std::string session_autosave_path() const;
  /// Writes the skeleton and the settings, each if it changed since the last autosave.
  void autosave();

  // grasps (session_jobs.cpp)
  void generate();
  void cancel_generation() { generation_.cancel(); }
  bool generating() const { return generation_.running(); }
  const Job<core::GraspSet>& generation() const { return generation_; }
  void wait_for_generation();
  /// "Suggest a skeleton" (CGAL mean-curvature flow) on a job; it replaces the skeleton as one undoable step.
  void suggest_skeleton();
  Job<geom::SkeletonSuggestion>& suggestion() { return suggest_job_; }
  bool suggesting() const { return suggest_job_.running(); }
  void wait_for_suggestion();
  /// The best grasp by Q (by q when nothing is robust) becomes the inspected one.
  void inspect_best();
  /// The inspected grasp joins the nominal grasps {N}.
  bool add_nominal();

  // piles, picks and sensing (session_piles.cpp)
  /// A pile on a job, its candidates rated with the top 10 % by Q as in the paper, or with plan_for_hold as
  /// pinch clear --plan-for-hold rates them: every robust grasp and its symmetric images, by λ as the part lies.
  void make_pile(unsigned seed);
  bool plan_for_hold = false;
  Job<PileResult>& pile_job() { return pile_job_; }
  void wait_for_pile();
  const std::optional<PileResult>& pile() const { return pile_; }
  bool show_pile = false;
  unsigned pile_seed = 1;
  void pick_best();
  bin_picking::PickEngine pick_engine = bin_picking::PickEngine::kBullet;
  Job<PickPlayback>& pick_job() { return pick_job_; }
  void wait_for_pick();
  const std::optional<PickPlayback>& pick() const { return pick_; }
  /// The frame shown: the last one at or before `time` (s, the pick's clock; the approach is negative).
  void show_pick_at(double time);
  /// While playing: the clock moves on by the frame's time.
  void advance_pick(double seconds);
  std::size_t pick_frame() const { return pick_frame_; }
  double pick_time() const { return pick_time_; }
  bool pick_playing = false;
  /// The outcome in words: what happened, the figures that decided it and their tolerances.
  std::string pick_summary() const;
  /// The pile seen by the camera of `camera_file` with `noise` on a job.
  void sense_pile(const std::string& camera_file, sensing::NoiseModel noise);
  Job<SensedResult>& sense_job() { return sense_job_; }
  void wait_for_sensing();
  const std::optional<SensedResult>& sensed() const { return sensed_; }
  SensedShow sensed_show = SensedShow::kEstimates;
  std::string sensed_summary() const;

  /// Collects every finished job and streams generation's glyphs: once a frame.
  void poll();
  /// Bumps when anything the viewport draws changed (the editor's revision counts the skeleton apart).
  int view_revision() const { return view_revision_; }
  void touch() { ++view_revision_; }

 private:
  io::GraspSelection hold_pool() const;
  std::string state_dir() const;
  /// The state folder's file of `kind` ("skeleton", "session") for the open part, named by its content hash.
  std::string state_file(const char* kind) const;
  void remember(const std::string& part);
  void apply_session_view(const render::Scene& view);  ///< its display fields only
  void recover_autosaves();
  void fit(std::optional<render::ViewDirection> direction, std::vector<Eigen::Isometry3d> poses);
  /// Runs `action` (returning whether it did what it was asked); what it throws goes to the status line as an error
  /// and gives false. Every file operation goes through it.
  template <class Action>
  bool reporting_errors(Action&& action) {
    try {
      return action();
    } catch (const std::exception& e) {
      status.error(e.what());
      return false;
    }
  }
  /// Collects a finished pile, pick or sensing job: `taken` gets its result; a cancelled one says `cancelled` on the
  /// status line, a failed one its error after `what` ("pick: ..."). The view redraws unless it was cancelled.
  template <class T, class Taken>
  void collect(Job<T>& job, const std::string& what, const std::string& cancelled, Taken&& taken) {
    if (!job.ready()) return;
    try {
      auto result = job.take();
      if (!result) return status.info(cancelled);
      taken(std::move(*result));
    } catch (const std::exception& e) {
      status.error(what + ": " + e.what());
    }
    touch();
  }
  void poll_generation();
  void poll_suggestion();
  void poll_pile();
  void poll_pick();
  void poll_sensing();

  int view_revision_ = 0;
  int autosaved_revision_ = -1;
  int saved_revision_ = 0;
  std::string autosaved_session_;
  Job<core::GraspSet> generation_;
  std::shared_ptr<GenerationPreview> preview_ = std::make_shared<GenerationPreview>();
  std::size_t preview_version_ = 0;
  std::chrono::steady_clock::time_point preview_shown_{};
  std::optional<core::GraspSet> previous_database_;  ///< the set shown before a running generation
  Job<geom::SkeletonSuggestion> suggest_job_;
  Job<PileResult> pile_job_;
  std::optional<PileResult> pile_;
  Job<PickPlayback> pick_job_;
  std::optional<PickPlayback> pick_;
  std::size_t pick_frame_ = 0;
  double pick_time_ = 0.0;
  Job<SensedResult> sense_job_;
  std::optional<SensedResult> sensed_;
};

}  // namespace pinch::studio
