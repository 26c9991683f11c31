// Skeleton authoring: nodes placed inside the part by the view ray's chord, chained segments, branches, joins,
// deletion, dragging and undo/redo.
#pragma once
#include <optional>
#include <vector>

#include "pinch/core/mesh.h"
#include "pinch/core/skeleton.h"
#include "pinch/geom/ray_chord.h"

namespace pinch::studio {

using geom::chord_midpoint;

class SkeletonEditor {
 public:
  const core::Skeleton& skeleton() const { return skeleton_; }
  void reset(const core::Skeleton& s);
  /// The whole skeleton replaced as one undoable step (a suggested skeleton, say).
  void replace(const core::Skeleton& s);
  /// A click that placed a point: a new node, joined to the active node by a segment; it becomes active.
  void add_node(const Eigen::Vector3d& p);
  /// A click on an existing node: joins it to the active node (if any, and not already joined); it becomes active.
  void click_node(int node);
  void end_chain() { active_ = -1; }
  void move_node(int node, const Eigen::Vector3d& p, bool new_step);
  void delete_node(int node);
  void delete_segment(int segment);
  bool undo();
  bool redo();
  int active() const { return active_; }
  bool can_undo() const { return !undo_.empty(); }
  bool can_redo() const { return !redo_.empty(); }
  std::size_t undo_depth() const { return undo_.size(); }  ///< the document's history counts the editor's steps
  int revision() const { return revision_; }  ///< bumps on every change, to rebuild views and autosave

 private:
  void checkpoint();
  core::Skeleton skeleton_;
  int active_ = -1;
  int revision_ = 0;
  std::vector<std::pair<core::Skeleton, int>> undo_, redo_;
};

}  // namespace pinch::studio
