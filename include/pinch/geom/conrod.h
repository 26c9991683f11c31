// The project's own connecting rod: a parametric solid (big end, small end, I-beam shank), its skeleton and grasps.
#pragma once
#include <string>
#include <vector>

#include "pinch/core/mesh.h"
#include "pinch/core/skeleton.h"

namespace pinch::geom {

/// Dimensions in mm. Part frame: big-end bore axis along z through the origin, rod axis along +y, the rod's
/// mid-plane is z = 0.
struct ConrodSpec {
  double centre_distance = 125.0;   ///< big-end to small-end bore centres
  double big_outer = 30.0, big_bore = 19.0, big_half_thickness = 11.0;
  double small_outer = 14.0, small_bore = 8.0, small_half_thickness = 9.0;
  double shank_half_width_big = 11.0, shank_half_width_small = 7.5;  ///< at each end of the shank
  double flange_width = 3.5, flange_half_thickness = 8.0, web_half_thickness = 2.5;
  double mesh_spacing = 1.5;       ///< marching-tetrahedra grid spacing of the scanned variant
};

/// A variant as from a laser scan: smooth surface noise of the given amplitude and a slight asymmetry.
struct ScanEffects {
  double noise_amplitude = 0.15;  ///< mm, peak of the summed noise field
  double asymmetry = 0.012;       ///< relative widening of the +x side and a small shear along the rod
  unsigned seed = 7;
};

/// Signed distance (negative inside) of the ideal con-rod: edges rounded, shank blended into the eyes by fillets.
double conrod_sdf(const ConrodSpec& spec, const Eigen::Vector3d& p);

/// The ideal part as CAD would model it: exact CSG (CGAL corefinement) of prisms, sharp edges, a few thousand triangles.
core::Mesh make_conrod_mesh(const ConrodSpec& spec);
/// The scan-like part: the SDF with rounded edges, filleted junctions and noise, meshed by marching tetrahedra
/// at spec.mesh_spacing (a dense, slightly irregular mesh, as scans are).
core::Mesh make_scanned_conrod_mesh(const ConrodSpec& spec, const ScanEffects& scan);

/// The 5-segment wire frame of Fig. 3: shank axis, three chords through the big-end wall, the small-end crown.
core::Skeleton conrod_skeleton(const ConrodSpec& spec);

/// A nominal grasp as people write it: grasp point, approach direction a and pinching direction p, part frame.
struct NominalGrasp {
  std::string name;
  Eigen::Vector3d point, approach, pinch;
};
/// The 6 intuitive top-down grasps of Fig. 7: three on the shank, two across the big-end wall, one on the small end.
std::vector<NominalGrasp> conrod_nominal_grasps(const ConrodSpec& spec);

}  // namespace pinch::geom
