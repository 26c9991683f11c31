// "Suggest a skeleton": CGAL's mean-curvature-flow curve skeleton of a closed part, simplified to a few straight
// segments that the user then edits (the paper draws S_p by hand; no peer tool suggests one).
#pragma once
#include <string>
#include <vector>

#include "pinch/core/gripper.h"
#include "pinch/core/params.h"
#include "pinch/core/skeleton.h"
#include "pinch/geom/part.h"

namespace pinch::geom {

struct SuggestOptions {
  /// Chains are cut into straight segments that stay within this distance of the curve skeleton, mm.
  /// 0: half the median local radius of the part (distance from skeleton to surface), at least 0.5 mm.
  double tolerance = 0.0;
  /// The mesh is first remeshed isotropically to about this many triangles: MCF needs well-shaped triangles, and
  /// its cost grows fast with their number.
  int triangles = 4000;
  /// A part whose largest principal extent is at most this (mm; the gripper's opening) fits between the fingers
  /// whole: its suggestion is one principal axis through the centre of mass (skeleton_refine.h).
  double opening_mm = core::GripperSpec{}.max_opening;
  /// The delta_d that generation will use (mm): a segment needs 2 delta_d for the three positions along d that
  /// robustness takes; a compact part's axis is a whole number of them.
  double delta_d = core::Params{}.delta_d;
  /// Straight runs: a node joining two segments that turn by at most this (rad) is merged away.
  double max_turn = 0.35;
};

struct SkeletonSuggestion {
  core::Skeleton skeleton;          ///< nodes inside the part, part frame, mm; part_file/part_sha256 filled in
  int curve_vertices = 0;           ///< vertices of CGAL's curve skeleton before simplification
  int pruned_branches = 0;          ///< short end branches removed as corner spurs
  int merged_nodes = 0;             ///< nodes of straight runs merged away
  std::string method;               ///< "principal axis" (a compact part) or "mean-curvature flow"
  int remeshed_to = 0;              ///< triangles MCF ran on, after remeshing
  double tolerance = 0.0;           ///< the simplification tolerance used, mm
  double median_radius = 0.0;       ///< median skeleton-to-surface distance, mm
  std::vector<std::string> warnings;  ///< one line each, e.g. nodes that had to be moved into the solid
};

/// Throws InputError(part.file, "mesh", why) for an open or non-manifold mesh, which MCF cannot contract.
/// Deterministic for a given mesh.
SkeletonSuggestion suggest_skeleton(const Part& part, const SuggestOptions& options = {});

}  // namespace pinch::geom
