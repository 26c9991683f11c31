// Closed, consistently wound triangle meshes from signed distance functions, by marching tetrahedra.
#pragma once
#include <functional>
#include <vector>

#include "pinch/core/mesh.h"

namespace pinch::geom {

/// The faces of a mesh that cross another face of it (indices into triangles), for mesh_sdf's check.
using CrossingFaces = std::function<std::vector<int>(const core::Mesh&)>;

/// f(p) < 0 inside. Samples f on a grid of spacing h over [lo, hi] (which must hold the whole solid with a margin)
/// and cuts each cube into six tetrahedra around its main diagonal, so neighbouring cubes share faces and the
/// surface is watertight and manifold. Triangles wind counter-clockwise seen from outside. Vertices are then
/// moved onto the zero set by three Newton steps along the numerical gradient (at most h/3); with
/// `crossing_faces` given (geom::self_intersecting_faces), the corners of faces that the moves made cross others
/// are put back where the marching put them, until none crosses.
core::Mesh mesh_sdf(const std::function<double(const Eigen::Vector3d&)>& f, const Eigen::Vector3d& lo,
                    const Eigen::Vector3d& hi, double h, const CrossingFaces& crossing_faces = nullptr);

}  // namespace pinch::geom
