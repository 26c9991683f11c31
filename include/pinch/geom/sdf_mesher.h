// Closed, consistently wound triangle meshes from signed distance functions, by marching tetrahedra.
#pragma once
#include <functional>

#include "pinch/core/mesh.h"

namespace pinch::geom {

/// f(p) < 0 inside. Samples f on a grid of spacing h over [lo, hi] (which must hold the whole solid with a margin)
/// and cuts each cube into six tetrahedra around its main diagonal, so neighbouring cubes share faces and the
/// surface is watertight and manifold. Triangles wind counter-clockwise seen from outside. Vertices are then
/// moved onto the zero set by three Newton steps along the numerical gradient (at most h/3).
core::Mesh mesh_sdf(const std::function<double(const Eigen::Vector3d&)>& f, const Eigen::Vector3d& lo,
                    const Eigen::Vector3d& hi, double h);

}  // namespace pinch::geom
