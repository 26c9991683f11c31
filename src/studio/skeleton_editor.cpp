// Skeleton editing with snapshot undo/redo.
#include "skeleton_editor.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace pinch::studio {

void SkeletonEditor::reset(const core::Skeleton& s) {
  skeleton_ = s;
  active_ = -1;
  undo_.clear();
  redo_.clear();
  ++revision_;
}

void SkeletonEditor::replace(const core::Skeleton& s) {
  checkpoint();
  skeleton_ = s;
  active_ = -1;
}

void SkeletonEditor::checkpoint() {
  undo_.emplace_back(skeleton_, active_);
  redo_.clear();
  ++revision_;
}

void SkeletonEditor::add_node(const Eigen::Vector3d& p) {
  checkpoint();
  skeleton_.nodes.push_back(p);
  const int n = static_cast<int>(skeleton_.nodes.size()) - 1;
  if (active_ >= 0) skeleton_.segments.push_back({active_, n});
  active_ = n;
}

void SkeletonEditor::click_node(int node) {
  if (node < 0 || node >= static_cast<int>(skeleton_.nodes.size())) return;
  if (active_ >= 0 && active_ != node) {
    const bool joined = std::any_of(skeleton_.segments.begin(), skeleton_.segments.end(), [&](const auto& s) {
      return (s[0] == active_ && s[1] == node) || (s[0] == node && s[1] == active_);
    });
    if (!joined) {
      checkpoint();
      skeleton_.segments.push_back({active_, node});
    }
  }
  active_ = node;
}

void SkeletonEditor::move_node(int node, const Eigen::Vector3d& p, bool new_step) {
  if (node < 0 || node >= static_cast<int>(skeleton_.nodes.size())) return;
  if (new_step) checkpoint();
  else ++revision_;
  skeleton_.nodes[node] = p;
}

void SkeletonEditor::delete_segment(int segment) {
  if (segment < 0 || segment >= static_cast<int>(skeleton_.segments.size())) return;
  checkpoint();
  skeleton_.segments.erase(skeleton_.segments.begin() + segment);
}

void SkeletonEditor::delete_node(int node) {
  if (node < 0 || node >= static_cast<int>(skeleton_.nodes.size())) return;
  checkpoint();
  skeleton_.nodes.erase(skeleton_.nodes.begin() + node);
  std::vector<std::array<int, 2>> kept;
  for (auto s : skeleton_.segments) {
    if (s[0] == node || s[1] == node) continue;
    for (int& k : s) k -= k > node;
    kept.push_back(s);
  }
  skeleton_.segments = kept;
  active_ = -1;
}

bool SkeletonEditor::undo() {
  if (undo_.empty()) return false;
  redo_.emplace_back(skeleton_, active_);
  std::tie(skeleton_, active_) = undo_.back();
  undo_.pop_back();
  ++revision_;
  return true;
}

bool SkeletonEditor::redo() {
  if (redo_.empty()) return false;
  undo_.emplace_back(skeleton_, active_);
  std::tie(skeleton_, active_) = redo_.back();
  redo_.pop_back();
  ++revision_;
  return true;
}

}  // namespace pinch::studio
