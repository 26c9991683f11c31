// The shells of a closed part that cross or contain one another, united so that their common volume counts once.
#pragma once
#include "pinch/core/mesh.h"

namespace pinch::geom {

struct ShellUnion {
  core::Mesh mesh;         ///< the surface with each crossing group replaced by its union; empty when nothing changed
  int united = 0;          ///< shells merged into others (a group of three that becomes one counts 2)
  /// shells in groups that could not be united, kept as they were: a shell crosses itself (corefinement throws), or
  /// the union would not be a manifold surface (shells that share an edge)
  int left_crossing = 0;
};

/// An assembly exported as one file (a pin through a bore, bodies that overlap) has shells that cross each other:
/// their divergence-theorem volume counts the overlap twice, which moves the mass and the centre of mass that the
/// load resistance needs. Shells of positive volume whose bounding boxes overlap are united with CGAL's
/// corefinement, group by group; a union that changes nothing (boxes overlap, solids do not) is not applied.
/// A group it cannot unite is counted in `left_crossing`: its shared volume, if any, still counts twice.
/// `closed` must be closed and wound outwards (mm). Deterministic: the result's order does not follow memory.
ShellUnion unite_crossing_shells(const core::Mesh& closed);

}  // namespace pinch::geom
