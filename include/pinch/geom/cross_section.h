// Planar cross-sections of a mesh, robust to open meshes: each triangle is cut on its own.
#pragma once
#include <Eigen/Geometry>
#include <vector>

#include "pinch/core/mesh.h"

namespace pinch::geom {

/// A piece of the section in the plane's 2-D coordinates (x along the frame's x axis, z along its z axis, mm).
struct SectionSegment {
  Eigen::Vector2d a, b;
  int triangle = -1;  ///< the triangle it came from, for its normal
};

/// Cuts the candidate triangles with the plane y = 0 of `frame` (frame maps plane coordinates to the part frame).
/// A vertex exactly on the plane counts as above it, so neighbouring triangles agree and no piece is doubled.
void slice_plane(const core::Mesh& mesh, const std::vector<int>& candidates, const Eigen::Isometry3d& frame,
                 std::vector<SectionSegment>& out);

/// Clips segment [a, b] to the box [x0, x1] x [z0, z1] (Liang-Barsky); false when nothing is left.
bool clip_to_box(Eigen::Vector2d& a, Eigen::Vector2d& b, double x0, double x1, double z0, double z1);

/// Triangle t's centroid and the distance to its farthest corner: the ball triangles_near tests it by.
struct TriangleBall {
  Eigen::Vector3d c;
  double r;
};
TriangleBall triangle_ball(const core::Mesh& mesh, int t);

/// Triangles that may touch the ball of `radius` about `centre` (conservative: by each triangle's bounding sphere).
std::vector<int> triangles_near(const core::Mesh& mesh, const Eigen::Vector3d& centre, double radius);

}  // namespace pinch::geom
