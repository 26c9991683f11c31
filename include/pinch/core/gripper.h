// A parallel-jaw gripper: palm, two plate fingers, and the grasp region Psi_g between the fingertips.
#pragma once
#include <algorithm>
#include <Eigen/Core>
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "pinch/core/mesh.h"

namespace pinch::core {

/// Dimensions in mm. Gripper frame G: origin at the grasp point (by default the centre of Psi_g),
/// x = pinching direction p (finger 1 at -x, finger 2 at +x), z = approach direction a (palm to
/// fingertips), y = z cross x. The fingertips lie in the plane z = insertion_depth.
struct GripperMeshes;

struct GripperSpec {
  std::string name = "parallel-jaw";
  double max_opening = 50.0;       ///< gap between the inner finger faces when fully open
  double finger_length = 100.0;    ///< along z, from the palm face to the fingertip
  double finger_width = 16.0;      ///< along y
  double finger_thickness = 8.0;   ///< along x
  double pad_length = 20.0;        ///< contact pad at the fingertip, along z: the height of Psi_g
  double insertion_depth = 10.0;   ///< grasp point to fingertip plane, along z
  double palm_width = 90.0;        ///< along x
  double palm_depth = 40.0;        ///< along y
  double palm_height = 30.0;       ///< along z
  /// Set for a gripper read from its maker's description: its solids are these meshes, and the dimensions
  /// above are their bounding boxes' (insertion_depth and pad_length give Psi_g's z range). Null: the box gripper.
  std::shared_ptr<const GripperMeshes> meshes;
};

/// A described gripper at its fully opened pose, in the gripper frame G above (mm).
struct GripperMeshes {
  std::array<Mesh, 3> solids;                      ///< [0] finger 1 (-x), [1] finger 2 (+x), [2] palm
  std::array<std::vector<std::string>, 3> links;   ///< the description's links that make up each solid
  /// each finger's pad link (its whole geometry), in G: what closes on the part in a simulated pick
  std::array<Mesh, 2> pads;
  /// Where the pads are along z as they close, for a linkage hand: (gap mm, shift of Psi_g along z mm), gap
  /// decreasing from max_opening. Empty: the pads move along x only.
  std::vector<std::array<double, 2>> pad_path;
  std::string file_json;  ///< the Pinch gripper file as recorded in every output (gripper_to_json)
};

/// An axis-aligned box in the gripper frame.
struct GripperBox {
  Eigen::Vector3d centre;
  Eigen::Vector3d half_extent;
};

/// The three solids of the fully opened gripper: [0] finger 1 (-x), [1] finger 2 (+x), [2] palm.
std::array<GripperBox, 3> open_gripper_solids(const GripperSpec& g);

/// The pads' contact disc radius a when nothing else says: half the pad's smaller side (pad length, finger width).
/// The load measure's torsion and tilt limits and the simulated picks' pads both use it.
inline double pad_contact_radius(const GripperSpec& g) { return 0.5 * std::min(g.pad_length, g.finger_width); }

/// Psi_g as a rectangle in the gripper's x-z plane: x in [-max_opening/2, +max_opening/2],
/// z in [insertion_depth - pad_length, insertion_depth].
struct GraspRegion {
  double x_min, x_max, z_min, z_max;
  const std::vector<std::array<double, 2>>* pad_path = nullptr;  ///< GripperMeshes::pad_path, or null
};

/// Psi_g's shift along z when the pads have closed to `gap` (mm): 0 without a pad path, else interpolated.
double pad_shift(const GraspRegion& r, double gap);
GraspRegion grasp_region(const GripperSpec& g);

/// Radius of the smallest ball about the grasp point that holds Psi_g.
double grasp_region_radius(const GripperSpec& g);

}  // namespace pinch::core
