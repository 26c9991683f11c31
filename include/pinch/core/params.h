// Generation parameters with the paper's Table I defaults (mm and radians); their limits and help: param_table.h.
#pragma once
#include <array>
#include <limits>
#include <string>

namespace pinch::core {

/// How q is computed: the exact support-function method, or qhull's full hull (the reference). Names: param_table.h.
enum class QualityMethod { kSupport, kQhull };

/// Defaults the picks' physics shares with the load the grasps are scored for (bin_picking/pick.h).
inline constexpr double kDefaultDensity = 7850.0;  // steel
inline constexpr double kDefaultGripForce = 40.0;
inline constexpr double kDefaultMu = 0.5;     // Coulomb friction at the pads: q, λ and the picks
inline constexpr int kDefaultConeEdges = 8;   // friction pyramid edges per contact

struct Params {
  double delta_d = 3.0;           ///< translational step Δd along each segment, mm
  double epsilon = 3.0;           ///< soft-finger tolerance ε, mm
  std::array<int, 3> rho{3, 3, 3};///< robustness region ρ in (d, θ, φ) samples, odd sizes
  double alpha = 2.0;             ///< stability exponent α in Q = q̂^α·r̂
  double mu = kDefaultMu;         ///< Coulomb friction coefficient
  int cone_edges = kDefaultConeEdges;  ///< friction pyramid edges per contact
  QualityMethod quality_method = QualityMethod::kSupport;
  /// R for the arc-length rule Δθ = Δφ = Δd / R; NaN means "mean distance from the part surface to the skeleton".
  double average_radius = std::numeric_limits<double>::quiet_NaN();
  double delta_theta = std::numeric_limits<double>::quiet_NaN();  ///< overrides Δd/R when finite
  double delta_phi = std::numeric_limits<double>::quiet_NaN();    ///< overrides Δd/R when finite
  // the load the grasp must hold (load_resistance.h): the part's weight under lift, the pads' grip
  double density = kDefaultDensity;        ///< kg/m³ of the part; its mass is this times the solid's volume
  double grip_force = kDefaultGripForce;   ///< N: each finger's force limit F
  double lift_acceleration = 2.5;          ///< m/s² of the lift's start, added to g
  /// a, mm: the pads' contact disc; NaN means half the pad's smaller side (pad length, finger width)
  double pad_radius = std::numeric_limits<double>::quiet_NaN();
  // the Monte-Carlo probability of holding (hold_probability.h): standard deviations of each draw's perturbation
  int draws = 0;                           ///< draws per robust grasp; 0: not computed
  double sigma_translation = 1.0;          ///< mm, per axis, of the grasp pose
  double sigma_rotation = 0.03;            ///< rad, per axis (rotation vector), of the grasp pose
  double sigma_mu = 0.1;                   ///< relative, of μ
  double sigma_mass = 0.05;                ///< relative, of the mass
  double sigma_com = 1.0;                  ///< mm, per axis, of the centre of mass
};

}  // namespace pinch::core
