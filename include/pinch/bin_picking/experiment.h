// The paper's experiment (§IV, Tables III-IV): many piles, {G} against {N}, valid picking options and a paired t-test.
#pragma once
#include <functional>
#include <vector>

#include "pinch/bin_picking/evaluate.h"
#include "pinch/bin_picking/statistics.h"
#include "pinch/core/gripper.h"
#include "pinch/core/mesh.h"
#include "pinch/core/pile.h"
#include "pinch/core/skeleton.h"
#include "pinch/geom/part.h"

namespace pinch::bin_picking {

struct ExperimentSpec {
  int piles = 100;
  core::PileSpec pile;        ///< pile i uses seed pile.seed + i
  EvaluateOptions evaluate;
  bool measure_penetration = true;
  int threads = 0;            ///< piles run in parallel; results do not depend on it
};

struct PileOutcome {
  unsigned seed = 0;
  int valid_generated = 0, valid_nominal = 0;  ///< valid picking options for {G} and {N}
  double max_penetration = 0.0;
  int touching_pairs = 0;
};

struct ExperimentResult {
  std::vector<PileOutcome> piles;
  PairedTTest test;  ///< {G} against {N}
};

/// Runs the experiment. `generated` and `nominal` are T_part_gripper grasp poses (best first).
/// The pile is simulated and measured on the part's solid (its wrap when open), the gripper checked on its surface.
ExperimentResult run_experiment(const geom::Part& part, const core::Skeleton& skeleton, const core::GripperSpec& gripper, const std::vector<Eigen::Isometry3d>& generated,
                                const std::vector<Eigen::Isometry3d>& nominal, const ExperimentSpec& spec,
                                const std::function<void(std::size_t, std::size_t)>& progress = {});

}  // namespace pinch::bin_picking
