// Robustness r (Eq. 1) over the region ρ of grid neighbours, the robust rules, and the overall quality Q (Eq. 2).
#pragma once
#include <array>
#include <vector>

#include "pinch/core/grasp_set.h"

namespace pinch::grasp {

/// Fills scores.r, scores.Q and the kRobust / kSigmaZero flags from scores.q and the sample statuses.
/// - ρ = (n_d, n_θ, n_φ), odd sizes centred on g_i; θ wraps around; d and φ do not, so samples within ρ/2 of a segment
///   end or of φ = 0 or π lack neighbours. Neighbourhoods never cross into another segment at a shared node: their
///   frames differ, so a step there is not a small pose error.
/// - robust: every sample of ρ exists, is feasible and is stable (q > 0), g_i included.
/// - r_i = 1 / sample standard deviation (N_ρ - 1) of q over ρ. σ = 0 (all equal) gets the largest finite r of the
///   set and the kSigmaZero flag, so it ranks with the best instead of dividing by zero.
/// - Q_i = (q_i / max q)^α · (r_i / max r), maxima over the robust set; 0 for the others.
void score_robustness(const core::GridShape& grid, const std::vector<core::GraspSample>& samples,
                      const std::array<int, 3>& rho, double alpha, core::GraspScores& scores);

}  // namespace pinch::grasp
