// Suggested skeletons that yield grasps: straight runs of short segments merged, and for compact parts the
// principal axes through the centre of mass (the paper's rule needs three positions along d within one segment).
#pragma once
#include <string>
#include <vector>

#include "pinch/core/mesh.h"
#include "pinch/core/skeleton.h"

namespace pinch::geom {

/// Removes each node that joins exactly two segments turning by at most `max_turn_rad` and lying within
/// `tolerance` mm of the segment that replaces them; repeats until none is left. Returns the nodes removed.
/// Node order is kept (unused nodes are dropped); the merged segment runs from its lower-numbered end's side.
int merge_straight_runs(core::Skeleton& skeleton, double tolerance, double max_turn_rad);

/// A compact part's skeleton: one segment through `centre_of_mass` along the first principal axis of `solid`
/// (area-weighted, largest spread first) on which it fits: an even number of `delta_d` steps long, at most 90 % of
/// the solid's extent on the shorter side, both ends inside `solid`. Empty when no axis takes 2 steps. When the two
/// largest spreads are within 5 % (a cube, a puck), the first axis is the largest-face normal in their eigenspace with
/// the most surface parallel to it, if that is at least twice the solver's axis's.
/// Deterministic.
core::Skeleton principal_axes_skeleton(const core::Mesh& solid, const Eigen::Vector3d& centre_of_mass, double delta_d);

/// The extents (mm) of `solid` along its principal axes, largest first.
Eigen::Vector3d principal_extents(const core::Mesh& solid, const Eigen::Vector3d& centre_of_mass);

}  // namespace pinch::geom
