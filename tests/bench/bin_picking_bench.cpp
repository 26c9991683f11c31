// Benchmarks of the online stage: one 25-part pile simulation, the pile's cost against its size, and one pile
// evaluation with {G} and {N} on one core.
#include <benchmark/benchmark.h>

#include "pinch/describe/gripper_file.h"
#include "pinch/bin_picking/evaluate.h"
#include "pinch/bin_picking/pile.h"
#include "pinch/geom/part.h"
#include "pinch/grasp/generate.h"
#include "pinch/grasp/score.h"
#include "pinch/grasp/select.h"
#include "pinch/io/json_files.h"
#include "pinch/io/nominal_file.h"
#include "support/test_paths.h"

using namespace pinch;

namespace {
struct Fixture {
  geom::Part part = geom::load_part(test::source_path("assets/parts/conrod/conrod.stl"), io::Units::kMillimetre);
  core::Skeleton skeleton = io::read_skeleton(test::source_path("assets/parts/conrod/skeleton.json"));
  core::GripperSpec gripper = describe::read_gripper_file(test::source_path("assets/grippers/parallel_jaw_50.json"));
};
const Fixture& fixture() {
  static const Fixture f;
  return f;
}
}  // namespace

static void BM_SimulatePile25(benchmark::State& state) {
  const auto& f = fixture();
  core::PileSpec spec;
  unsigned seed = 1;
  for (auto _ : state) {
    spec.seed = seed++;
    benchmark::DoNotOptimize(bin_picking::simulate_pile(f.part.mesh, f.skeleton, f.part.report.centre_of_mass, spec));
  }
}
BENCHMARK(BM_SimulatePile25)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

// the simulation alone (the model built once, as an experiment's piles share it) at 25, 50 and 100 parts
static void BM_SimulatePileOfSize(benchmark::State& state) {
  const auto& f = fixture();
  static const bin_picking::PileModel model(f.part.mesh, f.skeleton, f.part.report.centre_of_mass);
  core::PileSpec spec;
  spec.count = static_cast<int>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(bin_picking::simulate_pile(model, spec));
}
BENCHMARK(BM_SimulatePileOfSize)->Arg(25)->Arg(50)->Arg(100)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

static void BM_EvaluatePile(benchmark::State& state) {
  const auto& f = fixture();
  core::GraspSet set = grasp::generate_grasps(f.part, f.skeleton, f.gripper, core::Params{});
  grasp::score_grasps(set, core::Params{});
  std::vector<Eigen::Isometry3d> g, n;
  // {G}: the best grasps by Q, as many as the argument (the paper's {G} held 428; our top 10 % holds 62)
  for (std::size_t i : grasp::top_by_quality(set, 100.0))
    if (g.size() < static_cast<std::size_t>(state.range(0))) g.push_back(set.samples[i].pose);
  for (const auto& e : io::read_nominal_grasps(test::source_path("assets/parts/conrod/nominal.json"))) n.push_back(e.pose());
  core::PileSpec spec;
  const core::Pile pile = bin_picking::simulate_pile(f.part.mesh, f.skeleton, f.part.report.centre_of_mass, spec);
  const collide::SceneCollider scene(f.part.mesh, pile.poses, f.gripper);
  for (auto _ : state) {
    benchmark::DoNotOptimize(bin_picking::evaluate_pile(scene, pile, g));
    benchmark::DoNotOptimize(bin_picking::evaluate_pile(scene, pile, n));
  }
  state.counters["grasps"] = static_cast<double>(g.size() + n.size());
}
BENCHMARK(BM_EvaluatePile)->Arg(62)->Arg(428)->Unit(benchmark::kMillisecond)->UseRealTime();
