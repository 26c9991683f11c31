// What each worker of a many-pile experiment builds once for all its piles, and how it makes pile i.
#pragma once
#include "pinch/bin_picking/experiment.h"
#include "pinch/bin_picking/pile.h"

namespace pinch::bin_picking {

/// A worker's models (PartPileModels) and how it makes pile i. Not shared between workers: every FCL collision
/// object made on a BVH rewrites the BVH's local box, so two threads making them on one BVH race.
struct ExperimentWorker : PartPileModels {
  using PartPileModels::PartPileModels;
  /// pile i of the experiment: seed spec.seed + i
  core::Pile pile(const core::PileSpec& spec, int i, bool measure) const {
    core::PileSpec ps = spec;
    ps.seed = spec.seed + static_cast<unsigned>(i);
    return simulate_pile(model, ps, measure);
  }
};

}  // namespace pinch::bin_picking
