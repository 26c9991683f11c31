// Topology and mass properties of a part mesh: shells, closedness, volume, centre of mass, radii.
#pragma once
#include <string>
#include <vector>

#include "pinch/core/mesh.h"

namespace pinch::geom {

struct MeshReport {
  int vertices = 0, triangles = 0, shells = 0;
  int boundary_edges = 0;        ///< edges used by one triangle
  int non_manifold_edges = 0;    ///< edges used by more than two triangles
  int inconsistent_edges = 0;    ///< edges whose two triangles wind the same way
  bool closed = false;           ///< no boundary, no non-manifold edges, consistent winding
  core::Bounds bounds;
  double surface_area = 0.0;     ///< mm^2
  double volume = 0.0;           ///< mm^3
  Eigen::Vector3d centre_of_mass = Eigen::Vector3d::Zero();  ///< part frame, mm
  /// "solid": divergence theorem on a closed mesh. "solid-approx": the same on an open mesh (holes
  /// are small), "surface": area-weighted surface centroid, used when the open solid estimate is not credible.
  std::string mass_method;
  double max_radius = 0.0;       ///< largest centre-of-mass to vertex distance (GraspIt!'s torque scale), mm
  double mean_radius_com = 0.0;  ///< area-weighted mean surface distance to the centre of mass, mm
  bool inside_out = false;       ///< closed but with negative signed volume: winding was flipped
  std::vector<std::string> warnings;
};

/// Analyses a welded mesh. A mesh that is closed but inside out is reported and its volume made positive.
MeshReport analyse_mesh(const core::Mesh& mesh);

}  // namespace pinch::geom
