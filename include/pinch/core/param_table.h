// The one table of generation parameters: name, unit, limits and help, read by the JSON reader, the CLI and the studio.
#pragma once
#include <array>
#include <optional>
#include <string>
#include <string_view>

#include "pinch/core/params.h"

namespace pinch::core {

/// What every real-valued parameter has, whichever settings it belongs to: the one place its key, flag, label,
/// unit, limits and help are written.
struct ParamInfo {
  const char* key;    ///< its JSON field
  const char* flag;   ///< its command-line flag, or nullptr when it has none
  const char* label;  ///< its studio widget label
  const char* unit;   ///< "mm", "rad", "N", ... or "" (dimensionless)
  double lo, hi;      ///< inclusive limits, everywhere
  bool derived;       ///< NaN is allowed and means "derived from the part" (R, and Δθ, Δφ from Δd/R)
  const char* help;
};

/// A row of a parameter table: a real-valued member of the settings S (generation's Params, the box gripper's
/// GripperSpec, a pick's PickSpec, a pile's PileSpec and BinWalls). Its default is the member's initialiser in S's
/// header, nowhere else. The one type of every table: readers, flags and widgets take any of them.
template <typename S>
struct ParamRow : ParamInfo {
  double S::*field;
};
using RealParam = ParamRow<Params>;

/// Limits of the quantities both generation's table and the picks' (bin_picking/pick_param_table.h) hold
inline constexpr double kMuMax = 10.0;
inline constexpr double kDensityMin = 10.0, kDensityMax = 30000.0;  // kg/m³
inline constexpr double kForceMin = 0.1, kForceMax = 5000.0;        // N
inline constexpr double kLiftAccelerationMax = 100.0;               // m/s²

inline constexpr std::array<RealParam, 16> kRealParams{{
    {{"delta_d", "--delta-d", "delta d", "mm", 0.01, 1e4, false, "translational step Δd along each segment"}, &Params::delta_d},
    {{"epsilon", "--epsilon", "epsilon", "mm", 0.0, 1e4, false, "soft-finger tolerance ε"}, &Params::epsilon},
    {{"alpha", "--alpha", "alpha", "", 0.0, 100.0, false, "stability exponent α in Q = q̂^α·r̂"}, &Params::alpha},
    {{"mu", "--mu", "mu", "", 0.0, kMuMax, false, "Coulomb friction coefficient μ"}, &Params::mu},
    {{"average_radius", "--radius", "R", "mm", 0.01, 1e5, true,
     "average radius R for Δθ = Δφ = Δd/R (default: mean surface distance to the skeleton)"}, &Params::average_radius},
    {{"delta_theta", "--delta-theta", "delta theta", "rad", 1e-3, 3.141592653589793, true,
     "axial step Δθ (default: Δd/R)"}, &Params::delta_theta},
    {{"delta_phi", "--delta-phi", "delta phi", "rad", 1e-3, 3.141592653589793, true, "approach step Δφ (default: Δd/R)"}, &Params::delta_phi},
    {{"density", "--density", "density", "kg/m³", kDensityMin, kDensityMax, false, "the part's density (its mass: this times its volume)"}, &Params::density},
    {{"grip_force", "--grip-force", "grip force", "N", kForceMin, kForceMax, false, "each finger's force limit F"}, &Params::grip_force},
    {{"lift_acceleration", "--lift-acceleration", "lift acceleration", "m/s²", 0.0, kLiftAccelerationMax, false,
     "the lift's acceleration, added to g in the load"}, &Params::lift_acceleration},
    {{"pad_radius", "--pad-radius", "pad radius", "mm", 0.01, 1e4, true,
     "the pads' contact disc radius a (default: half the pad's smaller side)"}, &Params::pad_radius},
    {{"sigma_translation", "--sigma-translation", "sigma translation", "mm", 0.0, 100.0, false,
     "Monte Carlo: σ of the grasp position per axis"}, &Params::sigma_translation},
    {{"sigma_rotation", "--sigma-rotation", "sigma rotation", "rad", 0.0, 1.0, false,
     "Monte Carlo: σ of the grasp rotation per axis"}, &Params::sigma_rotation},
    {{"sigma_mu", "--sigma-mu", "sigma mu", "", 0.0, 1.0, false, "Monte Carlo: relative σ of μ"}, &Params::sigma_mu},
    {{"sigma_mass", "--sigma-mass", "sigma mass", "", 0.0, 1.0, false, "Monte Carlo: relative σ of the mass"}, &Params::sigma_mass},
    {{"sigma_com", "--sigma-com", "sigma com", "mm", 0.0, 100.0, false, "Monte Carlo: σ of the centre of mass per axis"}, &Params::sigma_com},
}};

/// An integer parameter (read from parameter files and set in the studio; neither has a flag of pinch generate);
/// `odd` ones are neighbourhood sizes, centred on the grasp.
struct IntParam {
  const char* key;
  const char* label;
  int lo, hi;
  bool odd;
  const char* help;
};
inline constexpr IntParam kConeEdges{"cone_edges", "cone edges", 3, 64, false, "edges of each contact's friction pyramid"};
inline constexpr IntParam kDraws{"draws", "draws", 0, 100000, false,
                                  "Monte Carlo draws per robust grasp for p_hold (0: not computed)"};
inline constexpr IntParam kRho{"rho", "rho (d, theta, phi)", 1, 99, true, "robustness region ρ: samples in d, θ and φ"};

/// Why `v` is not a value of `p` ("must be a number from 0 to 10"), or nothing when it is one. NaN is one only
/// for a derived parameter, and only where `allow_derived` (a file's null; a command-line value must be a number).
std::optional<std::string> why_not(const ParamInfo& p, double v, bool allow_derived = true);
std::optional<std::string> why_not(const IntParam& p, long v);
/// The help line with the unit, the default (NaN: none) and the limits, for --help and tooltips.
std::string help_with_default(const ParamInfo& p, double default_value);
template <typename S>
std::string help_with_default(const ParamRow<S>& p) {
  return help_with_default(p, S{}.*p.field);
}
const RealParam* find_real_param(std::string_view key);

std::string_view to_string(QualityMethod m);
std::optional<QualityMethod> parse_quality_method(std::string_view name);
inline constexpr const char* kQualityMethodNames = "\"support\" or \"qhull\"";

}  // namespace pinch::core
