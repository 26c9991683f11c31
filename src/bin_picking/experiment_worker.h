// What each worker of a many-pile experiment builds once for all its piles, and how it makes pile i.
#pragma once
#include <memory>

#include "pinch/bin_picking/experiment.h"
#include "pinch/bin_picking/pile.h"

namespace pinch::bin_picking {

/// The solid's hulls, BVH and gauge, and the surface's BVH for the gripper when the part has a separate solid (a
/// wrap). Not shared between workers: every FCL collision object made on a BVH rewrites the BVH's local box, so two
/// threads making them on one BVH race.
struct ExperimentWorker {
  PileModel model;
  std::unique_ptr<collide::PartModel> own_surface;
  ExperimentWorker(const geom::Part& part, const core::Skeleton& skeleton)
      : model(part.solid(), skeleton, part.report.centre_of_mass),
        own_surface(&part.solid() != &part.mesh ? std::make_unique<collide::PartModel>(part.mesh) : nullptr) {}
  /// the BVH the gripper is checked against
  const collide::PartModel& surface() const { return own_surface ? *own_surface : model.part_model(); }
  /// pile i of the experiment: seed spec.seed + i
  core::Pile pile(const core::PileSpec& spec, int i, bool measure) const {
    core::PileSpec ps = spec;
    ps.seed = spec.seed + static_cast<unsigned>(i);
    core::Pile pile = simulate_pile(model, ps);
    if (measure) measure_penetration(model, pile);
    return pile;
  }
};

}  // namespace pinch::bin_picking
