// Point-in-solid for any triangle mesh, by winding along rays (no acceleration: for a few points; MeshQueries for many).
#pragma once
#include "pinch/core/mesh.h"

namespace pinch::geom {

/// Point-in-solid by the winding number along a ray (non-zero: inside), voted over three fixed skew directions so
/// that open meshes and rays through edges still give a sensible answer. For one closed, outward-wound shell this
/// is ray parity; inside two shells that cross each other it is still inside.
bool is_inside(const core::Mesh& mesh, const Eigen::Vector3d& p);

}  // namespace pinch::geom
