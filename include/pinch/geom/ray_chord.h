// Ray-mesh chords: where a ray enters and leaves the part, to place skeleton nodes inside the material.
#pragma once
#include <optional>

#include "pinch/core/mesh.h"

namespace pinch::geom {

/// The middle of the first chord the ray cuts through the mesh (entry to exit), or the first hit on an open mesh.
std::optional<Eigen::Vector3d> chord_midpoint(const core::Mesh& mesh, const Eigen::Vector3d& origin, const Eigen::Vector3d& dir);

/// A point of a closed mesh's solid near p: p itself if it is inside, else the middle of the chord through the
/// material under the nearest vertex, along its normal. Nothing if that chord does not land inside either.
std::optional<Eigen::Vector3d> move_inside(const core::Mesh& mesh, const Eigen::Vector3d& p);

}  // namespace pinch::geom
