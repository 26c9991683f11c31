// Generation parameters with the paper's Table I defaults (mm and radians); their limits and help: param_table.h.
#pragma once
#include <array>
#include <limits>
#include <string>

namespace pinch::core {

/// How q is computed: the exact support-function method, or qhull's full hull (the reference). Names: param_table.h.
enum class QualityMethod { kSupport, kQhull };

struct Params {
  double delta_d = 3.0;           ///< translational step Δd along each segment, mm
  double epsilon = 3.0;           ///< soft-finger tolerance ε, mm
  std::array<int, 3> rho{3, 3, 3};///< robustness region ρ in (d, θ, φ) samples, odd sizes
  double alpha = 2.0;             ///< stability exponent α in Q = q̂^α·r̂
  double mu = 0.5;                ///< Coulomb friction coefficient
  int cone_edges = 8;             ///< friction pyramid edges per contact
  QualityMethod quality_method = QualityMethod::kSupport;
  /// R for the arc-length rule Δθ = Δφ = Δd / R; NaN means "mean distance from the part surface to the skeleton".
  double average_radius = std::numeric_limits<double>::quiet_NaN();
  double delta_theta = std::numeric_limits<double>::quiet_NaN();  ///< overrides Δd/R when finite
  double delta_phi = std::numeric_limits<double>::quiet_NaN();    ///< overrides Δd/R when finite
};

}  // namespace pinch::core
