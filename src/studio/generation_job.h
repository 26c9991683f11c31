// Grasp generation and scoring as a studio Job: progress over both stages, samples a second, cancel, and the
// glyphs evaluated so far streamed to the view.
#pragma once
#include <memory>

#include "job.h"
#include "pinch/core/grasp_set.h"
#include "pinch/core/gripper.h"
#include "pinch/core/params.h"
#include "pinch/core/skeleton.h"
#include "pinch/geom/part.h"
#include "pinch/io/grasp_selection_file.h"

namespace pinch::studio {

/// The glyphs evaluated so far: while sampling, every sample that found contacts (q = r = Q = 0, drawn smallest);
/// while scoring, every stable one with q (as r and Q too).
using GenerationPreview = Stream<io::GraspSelection>;

/// The work of one generation on copies of its inputs: generate, score, then lambda_patch, as `pinch generate` does.
/// A cancel stops it at the next sample; the job's result is then dropped.
Job<core::GraspSet>::Work generation_work(const geom::Part& part, const core::Skeleton& skeleton, const core::GripperSpec& gripper,
                                          const core::Params& params, std::shared_ptr<GenerationPreview> preview);

}  // namespace pinch::studio
