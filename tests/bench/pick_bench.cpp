// Benchmark of one simulated pick, in Bullet and in MuJoCo: the best option's best free grasp of {G} (top 10 % by Q) on a 25-part pile of the
// CAD con-rod, on one core.
#include <benchmark/benchmark.h>

#include "pinch/describe/gripper_file.h"
#include "pinch/bin_picking/evaluate.h"
#include "pinch/bin_picking/pick.h"
#include "pinch/bin_picking/pile.h"
#include "pinch/geom/part.h"
#include "pinch/grasp/generate.h"
#include "pinch/grasp/score.h"
#include "pinch/grasp/select.h"
#include "pinch/io/json_files.h"
#include "support/test_paths.h"

using namespace pinch;

// Arg: the engine, 0 Bullet, 1 MuJoCo.
static void BM_PickConrodPile25(benchmark::State& state) {
  const geom::Part part = geom::load_part(test::source_path("assets/parts/conrod/conrod.stl"), io::Units::kMillimetre);
  const core::Skeleton skeleton = io::read_skeleton(test::source_path("assets/parts/conrod/skeleton.json"));
  const core::GripperSpec gripper = describe::read_gripper_file(test::source_path("assets/grippers/parallel_jaw_50.json"));
  core::GraspSet set = grasp::generate_grasps(part, skeleton, gripper, core::Params{});
  grasp::score_grasps(set, core::Params{});
  std::vector<Eigen::Isometry3d> g;
  for (std::size_t i : grasp::top_by_quality(set, 10.0)) g.push_back(set.samples[i].pose);
  const bin_picking::PileModel model(part.solid(), skeleton, part.report.centre_of_mass);
  const core::Pile pile = bin_picking::simulate_pile(model, core::PileSpec{});
  const collide::SceneCollider scene(part.mesh, pile.poses, gripper);
  const bin_picking::PileRating rating = bin_picking::evaluate_pile(scene, pile, g);
  if (rating.ranked.empty()) return state.SkipWithError("the pile has no valid option");
  const auto& best = rating.ranked.front();
  const Eigen::Isometry3d at = pile.poses[best.part] * g[best.best];
  bin_picking::PickSpec spec;
  spec.engine = static_cast<bin_picking::PickEngine>(state.range(0));
  bin_picking::PickOutcome outcome{};
  for (auto _ : state) outcome = bin_picking::simulate_pick(model, pile, best.part, at, gripper, spec).outcome;
  state.SetLabel(std::string(bin_picking::name(spec.engine)) + ": " + std::string(bin_picking::name(outcome)));
}
BENCHMARK(BM_PickConrodPile25)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);
