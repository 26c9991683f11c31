// The pick's physical parameters as a parameter table (core/param_table.h), read by every verb that picks and by the
// files they write (the defaults are PickSpec's initialisers).
#pragma once
#include <nlohmann/json.hpp>

#include "pinch/bin_picking/pick.h"
#include "pinch/core/param_table.h"

namespace pinch::bin_picking {

/// One physical parameter of PickSpec, under its key in the "physics" object of an output file.
using PickParam = core::ParamRow<PickSpec>;

inline constexpr PickParam kPickParams[] = {
    {{"density_kg_m3", "--density", "density", "kg/m³", core::kDensityMin, core::kDensityMax, false, "the part's density (steel's by default)"}, &PickSpec::density},
    {{"mu", "--mu", "mu", "", 0, core::kMuMax, false, "friction between part and fingers (as q's model; parts on parts: its square)"}, &PickSpec::mu},
    {{"finger_force_N", "--finger-force", "finger force", "N", core::kForceMin, core::kForceMax, false, "each finger's force limit"}, &PickSpec::finger_force},
    {{"closing_speed_mm_s", "--closing-speed", "closing speed", "mm/s", 1, 1000, false, "each finger's closing speed"}, &PickSpec::closing_speed},
    {{"lift_speed_mm_s", "--lift-speed", "lift speed", "mm/s", 1, 2000, false, "the lift's speed, straight up"}, &PickSpec::lift_speed},
    {{"lift_height_mm", "--lift-height", "lift height", "mm", 1, 1000, false, "how high the part is lifted"}, &PickSpec::lift_height},
    {{"hold_time_s", "--hold-time", "hold time", "s", 0, 60, false, "how long it is held still after the lift"}, &PickSpec::hold_time},
    {{"standoff_mm", "--standoff", "standoff", "mm", 0, 1000, false, "how far back along the approach the gripper starts"}, &PickSpec::standoff},
    {{"time_step_s", "--time-step", "time step", "s", 1e-4, 0.02, false, "Bullet's fixed step"}, &PickSpec::time_step},
    {{"approach_speed_mm_s", nullptr, "approach speed", "mm/s", 1, 2000, false, "the approach's speed in the recorded frames"}, &PickSpec::approach_speed},
    {{"approach_step_mm", nullptr, "approach step", "mm", 0.1, 50, false, "the step between the approach's collision checks"}, &PickSpec::approach_step},
    {{"hold_slip_mm", nullptr, "hold slip", "mm", 0, 1000, false, "how far the part may move against the fingers and still be held"}, &PickSpec::hold_slip},
    {{"hold_rotation_deg", nullptr, "hold rotation", "deg", 0, 180, false, "how far the part may turn against the fingers and still be held"}, &PickSpec::hold_rotation},
    {{"finger_mass_kg", nullptr, "finger mass", "kg", 0.001, 100, false, "each finger's mass"}, &PickSpec::finger_mass},
    {{"settle_time_s", nullptr, "settle time", "s", 0, 60, false, "how long the pile may take to come to rest after a pick"}, &PickSpec::settle_time},
    {{"lift_acceleration_m_s2", nullptr, "lift acceleration", "m/s²", 0, core::kLiftAccelerationMax, false, "the lift's acceleration, added to g in lambda's load"}, &PickSpec::lift_acceleration},
};

/// Every parameter of `s` under its key, with μ between parts and a line on the engine: what made the picks.
inline nlohmann::json pick_spec_json(const PickSpec& s) {
  nlohmann::json j;
  for (const PickParam& p : kPickParams) j[p.key] = s.*p.field;
  j["mu_between_parts"] = s.mu * s.mu;
  j["engine"] = s.engine == PickEngine::kMujoco
                    ? "MuJoCo 2.2.2, fingers on force-limited velocity servos, the pads' own contact friction (condim 6, "
                      "elliptic cones: mu, torsional (2/3) mu a, rolling a)"
                    : "Bullet, fingers on force-limited slider motors, pad friction as a joint limited to 2 mu F and the soft-finger torque";
  return j;
}

}  // namespace pinch::bin_picking
