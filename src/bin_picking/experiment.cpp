// Piles simulated and rated in parallel, one pile per work item, outcomes in pile order.
#include "pinch/bin_picking/experiment.h"

#include <atomic>
#include <memory>
#include <thread>

#include "experiment_worker.h"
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
    const ExperimentWorker w(part, skeleton);
    for (int i; (i = next++) < spec.piles;) {
      const core::Pile pile = w.pile(spec.pile, i, spec.measure_penetration);
      const collide::SceneCollider scene(w.surface(), pile.poses, gripper, spec.pile.walls);
      PileOutcome& o = out.piles[i];
      o.seed = pile.spec.seed;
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
