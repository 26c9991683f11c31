// The studio document's undo history over skeleton and settings, and its session file content.
#include "document.h"

#include "pinch/grasp/measures.h"

#include <filesystem>

#include "pinch/io/json_files.h"

namespace pinch::studio {

void Document::begin_edit() {
  if (!before_) before_ = settings();
}

void Document::end_edit() {
  if (!before_) return;
  Settings before = std::move(*before_);
  before_.reset();
  if (same(before, settings())) return;
  sync();
  undo_.push_back({Step::kSettings, std::move(before)});
  redo_.clear();
  ++settings_revision_;
}

bool Document::step(std::vector<Entry>& from, std::vector<Entry>& to, bool (SkeletonEditor::*editor_step)()) {
  sync();
  if (from.empty()) return false;
  Entry e = std::move(from.back());
  from.pop_back();
  if (e.step == Step::kSkeleton) {
    (editor.*editor_step)();
    editor_depth_ = editor.undo_depth();
    to.push_back({Step::kSkeleton, {}});
  } else {
    to.push_back({Step::kSettings, settings()});
    restore(e.settings);
  }
  return true;
}

bool Document::undo() { return step(undo_, redo_, &SkeletonEditor::undo); }
bool Document::redo() { return step(redo_, undo_, &SkeletonEditor::redo); }

bool Document::can_undo() const { return sync(), !undo_.empty(); }
bool Document::can_redo() const { return sync(), !redo_.empty(); }

void Document::reset_history() {
  undo_.clear();
  redo_.clear();
  before_.reset();
  editor_depth_ = editor.undo_depth();
}

void Document::sync() const {
  const std::size_t depth = editor.undo_depth();
  if (depth < editor_depth_) {
    // the editor was reset behind the document's back: its old steps are gone, so are theirs here
    undo_.clear(), redo_.clear();
  } else if (depth > editor_depth_) {
    for (std::size_t k = editor_depth_; k < depth; ++k) undo_.push_back({Step::kSkeleton, {}});
    redo_.clear();  // a new step forgets what was undone, as in the editor
  }
  editor_depth_ = depth;
}

void Document::restore(const Settings& s) {
  params = s.params, gripper = s.gripper, nominal = s.nominal;
  ++settings_revision_;
}

bool Document::same(const Settings& a, const Settings& b) const {
  if (io::params_to_json(a.params) != io::params_to_json(b.params)) return false;
  if (io::gripper_to_json(a.gripper) != io::gripper_to_json(b.gripper)) return false;
  if (a.nominal.size() != b.nominal.size()) return false;
  for (std::size_t k = 0; k < a.nominal.size(); ++k)
    if (a.nominal[k].name != b.nominal[k].name || a.nominal[k].point != b.nominal[k].point ||
        a.nominal[k].approach != b.nominal[k].approach || a.nominal[k].pinch != b.nominal[k].pinch)
      return false;
  return true;
}

nlohmann::json Document::session_json(const render::Scene& view) const {
  nlohmann::json j{{"format", "pinch-session"}, {"version", 1}, {"units", "mm"}, {"frame", "part"},
                   {"part", {{"file", std::filesystem::absolute(view.part).string()}, {"units", view.units},
                             {"sha256", data.part->sha256}}},
                   {"skeleton", nlohmann::json::parse(io::skeleton_to_json(editor.skeleton()))},
                   {"gripper", nlohmann::json::parse(io::gripper_to_json(gripper))},
                   {"params", nlohmann::json::parse(io::params_to_json(params))},
                   {"view", {{"filter", render::name(view.filter)}, {"colour_by", render::name(view.colour_by)},
                             {"part_alpha", view.part_alpha}, {"wireframe", view.wireframe},
                             {"top_percent", view.top_percent}}}};
  j["nominal"] = nlohmann::json::array();
  for (const auto& n : nominal)
    j["nominal"].push_back({{"name", n.name}, {"point", {n.point.x(), n.point.y(), n.point.z()}},
                            {"approach", {n.approach.x(), n.approach.y(), n.approach.z()}},
                            {"pinch", {n.pinch.x(), n.pinch.y(), n.pinch.z()}}});
  return j;
}

std::vector<std::string> Document::colour_by_choices() const {
  std::vector<std::string> names;
  for (const grasp::Measure& m : grasp::measures()) {
    const bool held = data.database ? data.database->scores.values(m.name) != nullptr
                                    : (m.name == "q" || m.name == "r" || m.name == "Q" || m.name == "lambda");
    if (held) names.push_back(m.name);
  }
  return names;
}

}  // namespace pinch::studio
