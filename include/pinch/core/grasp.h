// One grasp sample of the dense grid: its index, pose, status and contacts (paper Fig. 4, Fig. 5).
#pragma once
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <string_view>
#include <vector>

namespace pinch::core {

/// Integer position of a sample in the (segment, d, θ, φ) grid; robustness needs its neighbours.
struct GridIndex {
  int segment = 0, i_d = 0, i_theta = 0, i_phi = 0;
  bool operator==(const GridIndex&) const = default;
};

/// What the sampler found. Only kContacts samples go on to quality. Feasible = not kCollision and not kTooWide.
enum class GraspStatus : std::uint8_t {
  kContacts = 0,   ///< feasible, contacts on both fingers
  kCollision = 1,  ///< the fully opened gripper hits the part (infeasible)
  kTooWide = 2,    ///< the cross-section reaches past a finger's inner face inside Psi_g (infeasible)
  kEmpty = 3,      ///< nothing between the fingers
  kOneSided = 4,   ///< the section touches one finger band only (degenerate extent along p)
};
std::string_view to_string(GraspStatus s);
inline bool is_feasible(GraspStatus s) { return s != GraspStatus::kCollision && s != GraspStatus::kTooWide; }

/// A contact on the part, in the part frame: normal is the part's unit surface normal pointing into the part.
struct Contact {
  Eigen::Vector3d point;
  Eigen::Vector3d normal;
  std::uint8_t finger = 0;  ///< 1 (at -p) or 2 (at +p)
};

/// Where one pad presses the part, as the load measure's soft contact needs it: with the pressure even over the
/// patch, the torque about the pad's normal is at most μN·torsion_radius (the patch's mean distance from its
/// centroid: (2/3)a on a disc of radius a), and the centre of pressure can move tilt_radius from the centroid
/// whichever way (the patch's least reach from it: a on the disc). Area 0: not found (grasp/contact_patch.h).
struct PadPatch {
  double area = 0.0;            ///< mm²
  double torsion_radius = 0.0;  ///< mm
  double tilt_radius = 0.0;     ///< mm
};

struct GraspSample {
  GridIndex index;
  double d = 0.0, theta = 0.0, phi = 0.0;  ///< mm, rad, rad
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< gripper frame G in the part frame (T_part_gripper)
  GraspStatus status = GraspStatus::kEmpty;
  std::uint32_t contact_begin = 0, contact_count = 0;  ///< range in GraspSet::contacts
};

}  // namespace pinch::core
