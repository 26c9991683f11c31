// What the Bullet and the MuJoCo picks share: the approach check, the hold's tolerances and the rest rule.
#pragma once
#include <Eigen/Geometry>
#include <vector>

#include "pile_model_impl.h"
#include "pinch/bin_picking/pick.h"

namespace pinch::bin_picking {

// after the pick, the moving parts are at rest once every one is slower than this (mm/s, and a tenth of it in rad/s)
// for this many steps in a row
constexpr double kRestSpeed = 5.0;
constexpr int kRestSteps = 12;
constexpr double kDecideTime = 0.25;  // s a pick runs on after the part broke the hold tolerances: how it failed
constexpr double kDraggedRise = 10.0;  // mm a neighbour must rise at least to count as dragged up with the part


/// The closing: `step` until both fingers have stopped (`grip`, the metres they have closed, moves less than a
/// hundredth of the closing speed a step for 12 steps: the drives stall against the part) or the stroke time plus
/// 0.5 s has passed (`time` is the pick's clock, s). Returns the grip width, mm.
template <class Step, class Grip>
double close_fingers(const core::GripperSpec& gripper, const PickSpec& spec, const double& time, Step step, Grip grip) {
  const double close_limit = gripper.max_opening / spec.closing_speed + 0.5;
  int still = 0;
  double last_grip = 0.0;
  while (time < close_limit && still < 12) {
    step();
    const double g = grip();
    still = std::abs(g - last_grip) < 0.01 * spec.closing_speed * 1e-3 * spec.time_step ? still + 1 : 0;
    last_grip = g;
  }
  return gripper.max_opening - grip() * 1e3;
}

inline double angle_deg(const Eigen::Matrix3d& R) { return Eigen::AngleAxisd(R).angle() * 180.0 / M_PI; }

/// The open gripper checked every approach_step mm from the stand-off in along -a (it is checked, not simulated).
/// False when it hits something: `result` then has the outcome, the blocker and (with `settle`) the unmoved pile.
/// `neighbours` gets the parts touching `part`; recorded frames go into result.frames.
bool approach_is_free(const PileModel::Impl& m, const core::Pile& pile, int part, const Eigen::Isometry3d& world_T_gripper,
                      const core::GripperSpec& gripper, const PickSpec& spec, int frame_every, bool settle,
                      PickResult& result, std::vector<int>& neighbours);

/// Each engine's pick once approach_is_free has passed: `result` holds the part's mass and the approach's frames.
PickResult pick_in_bullet(const PileModel::Impl& m, const core::Pile& pile, int part, const Eigen::Isometry3d& world_T_gripper,
                          const core::GripperSpec& gripper, const PickSpec& spec, int frame_every, bool settle,
                          const std::vector<int>& neighbours, PickResult result);
PickResult pick_in_mujoco(const PileModel::Impl& m, const core::Pile& pile, int part, const Eigen::Isometry3d& world_T_gripper,
                          const core::GripperSpec& gripper, const PickSpec& spec, int frame_every, bool settle,
                          const std::vector<int>& neighbours, PickResult result);

}  // namespace pinch::bin_picking
