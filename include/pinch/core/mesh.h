// The triangle mesh of a part, in millimetres, in the part frame (the file's own axes).
#pragma once
#include <Eigen/Core>
#include <vector>

namespace pinch::core {

/// A triangle soup with shared vertices. Triangles are counter-clockwise seen from outside.
struct Mesh {
  std::vector<Eigen::Vector3d> vertices;   ///< mm, part frame
  std::vector<Eigen::Vector3i> triangles;  ///< indices into vertices
};

/// Unit normal of triangle t by its winding (outward for a well-oriented closed mesh); zero if degenerate.
Eigen::Vector3d face_normal(const Mesh& mesh, int t);

/// Area of triangle t in mm^2.
double face_area(const Mesh& mesh, int t);

/// Axis-aligned bounds of all vertices; min > max for an empty mesh.
struct Bounds {
  Eigen::Vector3d min{1e300, 1e300, 1e300};
  Eigen::Vector3d max{-1e300, -1e300, -1e300};
  Eigen::Vector3d size() const { return (max - min).cwiseMax(0.0); }
  double diagonal() const { return size().norm(); }
};
Bounds bounds(const Mesh& mesh);

}  // namespace pinch::core
