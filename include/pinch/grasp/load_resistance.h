// Load resistance λ: the largest multiple of the part's weight under lift that a parallel-jaw grasp holds.
#pragma once
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <string_view>

#include "pinch/core/grasp.h"
#include "pinch/core/grasp_set.h"
#include "pinch/core/params.h"

namespace pinch::grasp {

/// Which limit stops the grasp from holding a larger load (the first reached as λ grows).
enum class BindingLimit : std::uint8_t {
  kNone = 0,          ///< no contacts on both fingers: λ = 0
  kFrictionCone = 1,  ///< the pads' tangential friction μ(N1 + N2)
  kTorsion = 2,       ///< the pads' torsional friction about the pinching axis, (2/3)μ a (N1 + N2)
  kPadTilt = 3,       ///< the pads' pressure moving to their rims, a (N1 + N2), against a moment across the axis
  kGripForce = 4,     ///< the load along the pinching axis reaches the grip force F
  kUnloaded = 5,      ///< no load at all (zero mass or gravity): λ is infinite, stored as kUnloadedLambda
};
inline constexpr std::array<std::string_view, 6> kBindingLimitNames{"none", "friction_cone", "torsion", "pad_tilt",
                                                                    "grip_force", "unloaded"};
inline std::string_view name(BindingLimit b) { return kBindingLimitNames[static_cast<int>(b)]; }

/// λ of an unloaded grasp, finite so that files and sorting keep working.
constexpr double kUnloadedLambda = 1e9;

/// The soft-pad model. Each finger's pad presses the part with a normal force N_j in [0, F] along the pinching axis
/// over its contact patch (core::PadPatch; grasp/contact_patch.h finds it). Coulomb friction over the patch bounds
/// the tangential force by μN_j; under uniform pressure the torque about the patch's normal is bounded by μN_j·b_j,
/// b_j the patch's mean distance from its centroid (the integral of μ·p·ρ over it; (2/3)a on a disc of radius a);
/// the centre of pressure can move c_j (the patch's least reach from its centroid) whichever way, so the moment
/// across the axis is bounded by N_j·c_j. The limits are taken as independent (a box, not a coupled limit surface).
/// The pinching line runs through the midpoint O of the two fingers' contact centroids along the gripper's x axis.
/// A grasp whose patches are not known (area 0) presses the disc of radius pad_radius on both pads.
struct LoadModel {
  double grip_force = core::kDefaultGripForce;  ///< F, N: each finger's force limit
  double mu = core::kDefaultMu;  ///< pad friction
  double pad_radius = 8.0;       ///< a, mm: the disc pressed where the patches are not known
  double mass = 0.1;             ///< kg
  double gravity = 9.81;         ///< m/s²
  double lift_acceleration = 0;  ///< m/s², along the lift (against gravity): the load is m (g + this)
  Eigen::Vector3d centre_of_mass = Eigen::Vector3d::Zero();  ///< part frame, mm
};

struct LoadResistance {
  double lambda = 0.0;
  BindingLimit binding = BindingLimit::kNone;
};

/// The closed form. With the load wrench (f, M) about O (f in N, M in N·mm) split along and across the pinching
/// axis x: both pads at F is best, save that a load along x takes |λ f_x| off one pad (finger 1's when f_x > 0,
/// the load pushing the part towards finger 2; call its radii b_o, c_o), so N1 + N2 = 2F - λ|f_x| and
///   λ = min( 2μF / (|f_t| + μ|f_x|),  μ(b1 + b2)F / (|M_x| + μ b_o |f_x|),  (c1 + c2)F / (|M_t| + c_o |f_x|),
///            F / |f_x| ),
/// each term one BindingLimit in order. Terms with a zero denominator are absent.
LoadResistance load_resistance_closed_form(const Eigen::Vector3d& force, const Eigen::Vector3d& moment,
                                           const Eigen::Vector3d& pinch_axis, const std::array<core::PadPatch, 2>& pads,
                                           const LoadModel& model);
/// The same with both pads pressing the disc of radius model.pad_radius.
LoadResistance load_resistance_closed_form(const Eigen::Vector3d& force, const Eigen::Vector3d& moment,
                                           const Eigen::Vector3d& pinch_axis, const LoadModel& model);

/// The load wrench about `origin` of the part's weight under lift: f = m (g + a_lift) · gravity_direction (N),
/// M = (c - origin) × f (N·mm). Frames: all part frame.
std::pair<Eigen::Vector3d, Eigen::Vector3d> load_wrench(const Eigen::Vector3d& origin, const Eigen::Vector3d& gravity_direction,
                                                        const LoadModel& model);

/// Where the pads press: the midpoint of the two fingers' contact centroids and the pinching axis (the pose's x),
/// part frame. Not valid without contacts on both fingers.
struct PinchLine {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero(), axis = Eigen::Vector3d::UnitX();
  std::array<core::PadPatch, 2> pads{};  ///< fingers 1 and 2; area 0: the model's disc
  bool valid = false;
};
PinchLine pinch_line(const core::Contact* contacts, std::size_t count, const Eigen::Isometry3d& pose,
                     const std::array<core::PadPatch, 2>& pads = {});

/// λ of a pinching line with gravity along `gravity_direction` (part frame); an invalid line: λ = 0, kNone.
LoadResistance load_resistance(const PinchLine& line, const Eigen::Vector3d& gravity_direction, const LoadModel& model);

/// λ of a grasp from its contacts (part frame, as find_contacts gives them) and its pads' patches at pose
/// T_part_gripper, with gravity along `gravity_direction` (a unit vector in the part frame). No contacts on one
/// finger: λ = 0, kNone.
LoadResistance load_resistance(const core::Contact* contacts, std::size_t count, const Eigen::Isometry3d& pose,
                               const std::array<core::PadPatch, 2>& pads, const Eigen::Vector3d& gravity_direction,
                               const LoadModel& model);

/// The model of a generated set: mass = params.density × set.volume, F, μ, the lift from params, a = set.pad_radius,
/// the set's centre of mass, g = 9.81 m/s².
LoadModel load_model(const core::GraspSet& set, const core::Params& params);

/// Offline, gravity points along the approach: a straight-down pick. The gravity direction is the pose's z axis.
inline Eigen::Vector3d straight_down_gravity(const Eigen::Isometry3d& pose) { return pose.linear().col(2); }

}  // namespace pinch::grasp
