// "Suggest a skeleton": CGAL's mean-curvature-flow curve skeleton of a closed part, simplified to a few straight
// segments that the user then edits (the paper draws S_p by hand; no peer tool suggests one).
#pragma once
#include <string>
#include <vector>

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
};

struct SkeletonSuggestion {
  core::Skeleton skeleton;          ///< nodes inside the part, part frame, mm; part_file/part_sha256 filled in
  int curve_vertices = 0;           ///< vertices of CGAL's curve skeleton before simplification
  int pruned_branches = 0;          ///< short end branches removed as corner spurs
  int remeshed_to = 0;              ///< triangles MCF ran on, after remeshing
  double tolerance = 0.0;           ///< the simplification tolerance used, mm
  double median_radius = 0.0;       ///< median skeleton-to-surface distance, mm
  std::vector<std::string> warnings;  ///< one line each, e.g. nodes that had to be moved into the solid
};

/// Throws InputError(part.file, "mesh", why) for an open or non-manifold mesh, which MCF cannot contract.
/// Deterministic for a given mesh.
SkeletonSuggestion suggest_skeleton(const Part& part, const SuggestOptions& options = {});

}  // namespace pinch::geom
