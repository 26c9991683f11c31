// Vertex welding: merges vertices closer than a tolerance and drops triangles that collapse.
#pragma once
#include "pinch/core/mesh.h"

namespace pinch::geom {

struct WeldResult {
  core::Mesh mesh;
  int merged_vertices = 0;       ///< vertices removed by merging
  int degenerate_triangles = 0;  ///< triangles dropped because two corners merged
  int duplicate_triangles = 0;   ///< triangles dropped because the same three corners appeared before
};

/// Welds with tolerance `relative_tolerance` times the bounding-box diagonal (1e-7 by default, as in
/// ../shared/parts/real/SOURCES.md). Deterministic: the first vertex of a cluster, in file order, is kept.
WeldResult weld(const core::Mesh& mesh, double relative_tolerance = 1e-7);

}  // namespace pinch::geom
