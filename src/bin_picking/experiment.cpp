// Piles simulated and rated in parallel, one pile per work item, outcomes in pile order.
#include "pinch/bin_picking/experiment.h"

#include <atomic>
#include <memory>
#include <thread>

#include "pinch/bin_picking/pile.h"
#include "pinch/core/parallel.h"

namespace pinch::bin_picking {

ExperimentResult run_experiment(const geom::Part& part, const core::Skeleton& skeleton, const core::GripperSpec& gripper, const std::vector<Eigen::Isometry3d>& generated,
                                const std::vector<Eigen::Isometry3d>& nominal, const ExperimentSpec& spec,
                                const std::function<void(std::size_t, std::size_t)>& progress) {
  ExperimentResult out;
  out.piles.resize(spec.piles);
  std::atomic<int> next{0};
  std::atomic<std::size_t> done{0};
  auto worker = [&] {
    // built once per worker for all its piles: the solid's hulls, BVH and gauge, and the surface's BVH for the
    // gripper when the part has a separate solid (a wrap). Not shared between workers: every FCL collision object
    // made on a BVH rewrites the BVH's local box, so two threads making them on one BVH race
    const PileModel model(part.solid(), skeleton, part.report.centre_of_mass);
    const std::unique_ptr<collide::PartModel> own_surface =
        &part.solid() != &part.mesh ? std::make_unique<collide::PartModel>(part.mesh) : nullptr;
    const collide::PartModel& surface = own_surface ? *own_surface : model.part_model();
    for (int i; (i = next++) < spec.piles;) {
      core::PileSpec ps = spec.pile;
      ps.seed = spec.pile.seed + static_cast<unsigned>(i);
      core::Pile pile = simulate_pile(model, ps);
      if (spec.measure_penetration) measure_penetration(model, pile);
      const collide::SceneCollider scene(surface, pile.poses, gripper, ps.walls);
      PileOutcome& o = out.piles[i];
      o.seed = ps.seed;
      o.valid_generated = evaluate_pile(scene, pile, generated, spec.evaluate).valid_options();
      o.valid_nominal = evaluate_pile(scene, pile, nominal, spec.evaluate).valid_options();
      o.max_penetration = pile.max_penetration;
      o.touching_pairs = pile.touching_pairs;
      const std::size_t d = ++done;
      if (progress) progress(d, spec.piles);
    }
  };
  core::run_workers(spec.threads, static_cast<std::size_t>(std::max(spec.piles, 0)), worker);
  std::vector<double> g, n;
  for (const auto& o : out.piles) {
    g.push_back(o.valid_generated);
    n.push_back(o.valid_nominal);
  }
  if (spec.piles >= 2) out.test = paired_t_test(g, n);
  return out;
}

}  // namespace pinch::bin_picking
