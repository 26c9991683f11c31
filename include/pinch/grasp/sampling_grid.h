// The dense (segment, d, θ, φ) grid of Fig. 4: step sizes, loop counts, flat indices and gripper poses.
#pragma once
#include <cmath>
#include <Eigen/Geometry>
#include <cstddef>
#include <vector>

#include "pinch/core/grasp_set.h"
#include "pinch/core/params.h"
#include "pinch/core/skeleton.h"

namespace pinch::grasp {

/// Frame of segment s_i from node a to node b: t = (b - a)/L_i; u0 = the world axis least aligned with t
/// (lowest index on ties), made orthogonal to t; v0 = t x u0.
struct SegmentFrame {
  Eigen::Vector3d origin, t, u0, v0;
  double length = 0.0;
};
SegmentFrame segment_frame(const core::Skeleton& s, int i);

/// Gripper frame at (d, θ, φ), in the part frame: p = cos θ·u0 + sin θ·v0 (pinching direction, gripper x),
/// a = cos φ·(t x p) + sin φ·t (approach, gripper z), y = a x p, origin = node a + d·t.
Eigen::Isometry3d grasp_pose(const SegmentFrame& f, double d, double theta, double phi);

/// Loop counts: n_d[i] = floor(L_i/Δd) + 1 (d = 0 .. L_i), n_θ = floor((2π - Δθ)/Δθ) + 1, n_φ = floor(π/Δφ) + 1,
/// each with a 1e-9 relative tolerance (see loop_count) so rounding neither adds nor drops a step.
/// Builds the grid. `average_radius` is R (mm); Δθ and Δφ come from params when finite, else Δd / R, widened
/// together (by 2 % steps) until the grid has at most kSampleBudget samples. The paper's Δd / R is a density for a
/// skeleton that follows the part; one that covers a little of a large part gets an R of the part's size and
/// millions of orientations. grid.paper_total keeps the count before the budget. For a thin part the rule gives
/// the opposite: a 6 mm wire ring (R = 3 mm) gets Δθ = 1 rad, 6 axial steps, and a 3x3x3 neighbourhood of ±57°
/// that no grasp survives, so Δd / R is taken no coarser than kMostAngleStep (the paper's con-rod, R = 12 mm, and
/// ours, 9.4 mm, are finer than it already).
constexpr std::size_t kSampleBudget = 60'000;
constexpr double kMostAngleStep = M_PI / 8;  // rad
core::GridShape make_grid(const core::Skeleton& s, const core::Params& params, double average_radius);

/// Loop count of "for x = 0 to limit step delta", with a relative tolerance.
int loop_count(double limit, double delta);

}  // namespace pinch::grasp
