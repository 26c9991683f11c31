// Scores a generated grasp set: q for every sample with contacts (in parallel), then r, the robust rules and Q.
#pragma once
#include <atomic>
#include <functional>

#include "pinch/core/grasp_set.h"
#include "pinch/core/params.h"
#include "pinch/grasp/generate.h"

namespace pinch::grasp {

/// Uses params.mu, cone_edges, rho and alpha, and the set's centre of mass and R_max. Deterministic for any thread
/// count. options.progress counts samples with contacts.
void score_grasps(core::GraspSet& set, const core::Params& params, const GenerateOptions& options = {},
                  PhaseTimes* times = nullptr);

/// What `pinch generate` computes: generate_grasps, score_grasps, lambda_patch, and p_hold (hold_probability) when
/// params.draws > 0. options.progress counts each phase's own units from 0 again. A set to be written records its
/// inputs first (io::record_inputs).
core::GraspSet generate_and_score(const geom::Part& part, const core::Skeleton& skeleton, const core::GripperSpec& gripper,
                                  const core::Params& params, const GenerateOptions& options = {});

}  // namespace pinch::grasp
