// Simulated picks (beyond the paper): the open gripper goes in along its approach, closes its fingers on the part
// up to a force limit, lifts it and holds it, in Bullet, with the rest of the pile dynamic around it.
#pragma once
#include <Eigen/Geometry>
#include <array>
#include <string_view>
#include <vector>

#include "pinch/bin_picking/evaluate.h"
#include "pinch/bin_picking/pile.h"
#include "pinch/collide/scene_collider.h"
#include "pinch/core/gripper.h"
#include "pinch/core/params.h"
#include "pinch/core/pile.h"

namespace pinch::bin_picking {

/// The physics engine of a pick. Bullet holds the part by a grip joint whose motors give at most the pads' Coulomb
/// limits (its stiff contacts creep); MuJoCo by its own contact friction at the pads (condim 6: tangential μ,
/// torsional (2/3)μa, rolling a; elliptic cones), the load measure's model.
enum class PickEngine { kBullet, kMujoco };
inline constexpr std::array<std::string_view, 2> kPickEngineNames{"bullet", "mujoco"};
inline std::string_view name(PickEngine e) { return kPickEngineNames[static_cast<int>(e)]; }

/// The physics of a pick. SI units where the name says so, mm and s otherwise. Every field is written into the
/// output of `pinch pick`.
struct PickSpec {
  double density = core::kDefaultDensity;  ///< kg/m³ of the part; its mass is this times the mesh's volume
  double mu = core::kDefaultMu;  ///< Coulomb friction between part and fingers, as in q's model (parts on parts: μ²)
  double finger_force = core::kDefaultGripForce;  ///< N: each finger's force limit while closing and holding
  /// m/s²: only λ's load (grasp_loads.h) uses it; the simulated lift starts at its speed at once
  double lift_acceleration = core::Params{}.lift_acceleration;
  double closing_speed = 50.0;    ///< mm/s of each finger
  double lift_speed = 100.0;      ///< mm/s, straight up (world +z)
  double lift_height = 100.0;     ///< mm
  double hold_time = 1.0;         ///< s, still, after the lift
  double standoff = kPlanApproachPath;  ///< mm: the approach starts this far back along -a (the planner checks that far)
  double approach_step = 2.0;     ///< mm between the approach path's collision checks
  double approach_speed = 100.0;  ///< mm/s: only how recorded frames show the approach (it is checked, not simulated)
  double time_step = 1.0 / 240.0; ///< s: Bullet's fixed step
  double hold_slip = 5.0;         ///< mm: the most the part may move against the fingers, from grip to end of hold
  double hold_rotation = 5.0;     ///< deg: the most it may turn against them over the same time
  double finger_mass = 0.1;       ///< kg of each finger (the palm is driven, massless)
  double settle_time = 2.0;       ///< s: when asked, the most the pile is left to come to rest after the pick
  PickEngine engine = PickEngine::kBullet;
};

/// mm: Bullet's pick cuts each time_step into substeps so that the grip force F moves the part (mass m) by at most
/// this in one of them (F dt² / m). Larger, a light part squeezed at 40 N jitters between the pads and is thrown out
/// (an 18 mm screw of 38 g, at 1/240 s: 18 mm a step); the bundled con-rod (0.47 kg, 1.5 mm) takes one substep.
inline constexpr double kMostStepTravel = 1.5;
inline constexpr int kMostSubsteps = 16;  ///< a part of a few grams is picked at 16 substeps, not hundreds

/// What happened. Every failure has its reason.
enum class PickOutcome {
  kSuccess,            ///< lifted and held: moved with the fingers by less than the hold tolerances
  kCollidedOnApproach, ///< the open gripper hit a part, the ground or a wall on its way in
  kMissed,             ///< the fingers closed without both pads on the part
  kSlipped,            ///< the part slid out of (or along) the fingers during the lift or the hold
  kRotatedOut,         ///< the part turned between the fingers beyond the hold tolerance
  kDraggedNeighbour,   ///< another part came up with it
  kPinned,             ///< a neighbour lay on the part and kept it down
};
inline constexpr std::array<std::string_view, 7> kPickOutcomeNames{
    "success", "collided_on_approach", "missed", "slipped", "rotated_out", "dragged_neighbour", "pinned"};
inline std::string_view name(PickOutcome o) { return kPickOutcomeNames[static_cast<int>(o)]; }

/// Poses during a pick, world frame, mm: every part's and the three gripper solids' ([0] finger 1, [1] finger 2,
/// [2] palm, as core::open_gripper_solids), at a moment of the pick.
struct PickFrame {
  double time = 0.0;  ///< s since the fingers started to close; the approach has negative times
  std::vector<Eigen::Isometry3d> parts;  ///< world_T_part
  std::array<Eigen::Isometry3d, 3> gripper;  ///< world_T_solid, the solid's centre and the gripper's axes
};

struct PickResult {
  PickOutcome outcome = PickOutcome::kSuccess;
  collide::Blocker blocker;     ///< kCollidedOnApproach: the ground, a wall or the part hit
  double mass = 0.0;            ///< kg
  double lifted = 0.0;          ///< mm the part rose
  double hold_slip = 0.0;       ///< mm it moved against the fingers from the grip to the end of the hold
  double hold_rotation = 0.0;   ///< deg it turned against them over the same time
  double grip_width = 0.0;      ///< mm between the finger pads when they stopped
  int neighbour_lifted = -1;    ///< kDraggedNeighbour: the part that came up with it
  std::vector<PickFrame> frames;  ///< when asked for: every `frame_every` steps
  /// when asked to settle: world_T_part of every part once the gripper has let go (or, on success, carried the part
  /// off: its entry is where it is held) and the parts that moved have come to rest
  std::vector<Eigen::Isometry3d> after;
};

/// Picks part `part` of `pile` with the gripper at `world_T_gripper` (the grasp: gripper frame x = pinching
/// direction, z = approach, origin at the grasp point; world frame, mm). Deterministic. `frame_every` > 0 records
/// the poses every that many steps (and at the end of each phase). `settle`: afterwards the gripper lets go and the
/// pile is left to come to rest (PickResult::after).
/// Runs spec.engine's pick (Bullet or MuJoCo: the same approach check, closing, lift, hold, tolerances and
/// reasons). Throws InputError(pile's part file, "", ...) when MuJoCo cannot build the scene.
PickResult simulate_pick(const PileModel& model, const core::Pile& pile, int part, const Eigen::Isometry3d& world_T_gripper,
                         const core::GripperSpec& gripper, const PickSpec& spec, int frame_every = 0, bool settle = false);

}  // namespace pinch::bin_picking
