// The pick's physical parameters as a table: JSON key, flag, limits and help for each PickSpec field, read by every
// verb that picks and by the files they write (the defaults are PickSpec's initialisers).
#pragma once
#include <nlohmann/json.hpp>

#include "pinch/bin_picking/pick.h"

namespace pinch::bin_picking {

struct PickParam {
  const char* key;   ///< field of the "physics" object of an output file
  const char* flag;  ///< command-line flag, or nullptr when it is not one
  double PickSpec::*field;
  double lo, hi;
  const char* help;
};

inline constexpr PickParam kPickParams[] = {
    {"density_kg_m3", "--density", &PickSpec::density, 10, 30000, "kg/m³ of the part (default steel)"},
    {"mu", "--mu", &PickSpec::mu, 0, 5, "friction between part and fingers (as q's model)"},
    {"finger_force_N", "--finger-force", &PickSpec::finger_force, 0.1, 5000, "N: each finger's force limit"},
    {"closing_speed_mm_s", "--closing-speed", &PickSpec::closing_speed, 1, 1000, "mm/s of each finger"},
    {"lift_speed_mm_s", "--lift-speed", &PickSpec::lift_speed, 1, 2000, "mm/s, straight up"},
    {"lift_height_mm", "--lift-height", &PickSpec::lift_height, 1, 1000, "mm"},
    {"hold_time_s", "--hold-time", &PickSpec::hold_time, 0, 60, "s, still after the lift"},
    {"standoff_mm", "--standoff", &PickSpec::standoff, 0, 1000, "mm back along the approach where it starts"},
    {"time_step_s", "--time-step", &PickSpec::time_step, 1e-4, 0.02, "s, Bullet's fixed step"},
    {"approach_speed_mm_s", nullptr, &PickSpec::approach_speed, 1, 2000, "mm/s the recorded frames show the approach at"},
    {"approach_step_mm", nullptr, &PickSpec::approach_step, 0.1, 50, "mm between the approach's collision checks"},
    {"hold_slip_mm", nullptr, &PickSpec::hold_slip, 0, 1000, "mm the part may move against the fingers"},
    {"hold_rotation_deg", nullptr, &PickSpec::hold_rotation, 0, 180, "deg the part may turn against the fingers"},
    {"finger_mass_kg", nullptr, &PickSpec::finger_mass, 0.001, 100, "kg of each finger"},
    {"settle_time_s", nullptr, &PickSpec::settle_time, 0, 60, "s the pile may take to come to rest after a pick"},
    {"lift_acceleration_m_s2", nullptr, &PickSpec::lift_acceleration, 0, 100, "m/s² added to g in lambda's load"},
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
