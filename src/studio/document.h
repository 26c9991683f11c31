// The studio's document: what a session holds (part, skeleton, gripper, parameters, {N}, grasp set), one undo history
// over all of it, and the session file's content.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "pinch/core/gripper.h"
#include "pinch/core/params.h"
#include "pinch/io/nominal_file.h"
#include "pinch/render/scene.h"
#include "skeleton_editor.h"

namespace pinch::studio {

class Document {
 public:
  render::SceneData data;  ///< the loaded part, the skeleton as last drawn, the grasp set, the pile
  SkeletonEditor editor;   ///< the skeleton being drawn; its steps are steps of this document's history
  core::Params params;
  core::GripperSpec gripper;
  std::vector<io::NominalGraspEntry> nominal;  ///< part frame, mm

  /// A change of the parameters, the gripper or {N} is one undoable step: begin_edit before it (a widget becomes
  /// active), end_edit after it (the widget is let go). A begin_edit ended with nothing changed leaves no step.
  void begin_edit();
  void end_edit();
  /// One change made at once (a script's `set`, a nominal grasp added) as one step.
  template <class Change>
  void edit(Change&& change) {
    begin_edit();
    change();
    end_edit();
  }
  /// Undoes the last step, of the skeleton or of the settings, whichever came last.
  bool undo();
  bool redo();
  bool can_undo() const;
  bool can_redo() const;
  /// A new part, skeleton file or session: the history starts again.
  void reset_history();
  /// Bumps with every change of the parameters, gripper or {N} (the session autosave watches it).
  int settings_revision() const { return settings_revision_; }

  /// The measures glyphs can be coloured by: those of the registry the open database holds, in registry order
  /// (a selection file holds q, r, Q and lambda).
  std::vector<std::string> colour_by_choices() const;

  /// The session file's content, without the grasp set; `view` gives the part's path and units and the display
  /// fields a session keeps.
  nlohmann::json session_json(const render::Scene& view) const;

 private:
  struct Settings {
    core::Params params;
    core::GripperSpec gripper;
    std::vector<io::NominalGraspEntry> nominal;
  };
  Settings settings() const { return {params, gripper, nominal}; }
  void restore(const Settings& s);
  bool same(const Settings& a, const Settings& b) const;
  /// The editor's steps since the last look join the history (the app edits the skeleton through the editor).
  void sync() const;
  enum class Step { kSkeleton, kSettings };
  struct Entry {
    Step step;
    Settings settings;  ///< kSettings: the settings to go back (or forward) to
  };
  /// Undo or redo: the last entry of `from` is carried out and its opposite goes onto `to`.
  bool step(std::vector<Entry>& from, std::vector<Entry>& to, bool (SkeletonEditor::*editor_step)());
  mutable std::vector<Entry> undo_, redo_;
  mutable std::size_t editor_depth_ = 0;
  std::optional<Settings> before_;
  int settings_revision_ = 0;
};

}  // namespace pinch::studio
