// p_hold: the Monte-Carlo probability that a grasp holds (λ >= 1) when its pose, μ, the mass and the centre of mass
// are uncertain; each draw recomputes collision and contacts from the mesh.
#pragma once
#include <cstdint>
#include <vector>

#include "pinch/core/grasp_set.h"
#include "pinch/core/gripper.h"
#include "pinch/core/params.h"
#include "pinch/geom/part.h"
#include "pinch/grasp/generate.h"

namespace pinch::grasp {

/// One draw's perturbation, as standard normal numbers z: the pose T' = T · (translation σ_t z_t, rotation vector
/// σ_r z_r) in the gripper frame; μ' = max(0, μ (1 + σ_μ z)); m' = max(0, m (1 + σ_m z)); c' = c + σ_c z_c.
/// Draw k of sample i comes from a SplitMix64 stream seeded by (i, k) through Box-Muller, so the draws are the same
/// bytes on any thread count and any platform.
struct Draw {
  Eigen::Vector3d translation, rotation, centre_of_mass;  ///< z's, per axis
  double mu = 0.0, mass = 0.0;
};
Draw standard_draw(std::uint64_t sample, std::uint64_t draw);

/// For the robust samples of a scored set (others get 0): the share of params.draws draws whose perturbed grasp is
/// free of the part, has contacts on both fingers and has λ >= 1 for a straight-down pick. draws = 0: empty.
/// options.progress counts robust samples; options.cancel stops it (throws Cancelled).
std::vector<double> hold_probability(const geom::Part& part, const core::GripperSpec& gripper, const core::Params& params,
                                     const core::GraspSet& set, const GenerateOptions& options = {});

}  // namespace pinch::grasp
