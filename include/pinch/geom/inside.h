// Point-in-solid for any triangle mesh, by ray parity (no acceleration: for a few points; MeshQueries for many).
#pragma once
#include "pinch/core/mesh.h"

namespace pinch::geom {

/// Point-in-solid by ray parity, voted over three fixed skew directions so that open meshes and rays through
/// edges still give a sensible answer.
bool is_inside(const core::Mesh& mesh, const Eigen::Vector3d& p);

}  // namespace pinch::geom
