// Benchmarks of the offline stage on the bundled con-rod (run by hand or by scripts/bench; never by ctest).
#include <benchmark/benchmark.h>

#include "pinch/grasp/generate.h"
#include "pinch/grasp/score.h"
#include "pinch/io/json_files.h"
#include "support/test_paths.h"

using namespace pinch;

static void BM_GenerateConrod(benchmark::State& state) {
  const geom::Part part = geom::load_part(test::source_path("assets/parts/conrod/conrod.stl"), io::Units::kMillimetre);
  const auto skel = io::read_skeleton(test::source_path("assets/parts/conrod/skeleton.json"));
  const auto gripper = io::read_gripper(test::source_path("assets/grippers/parallel_jaw_50.json"));
  grasp::GenerateOptions o;
  o.threads = static_cast<int>(state.range(0));
  std::size_t samples = 0;
  for (auto _ : state) {
    auto set = grasp::generate_grasps(part, skel, gripper, core::Params{}, o);
    samples = set.samples.size();
    benchmark::DoNotOptimize(set);
  }
  state.counters["samples"] = static_cast<double>(samples);
  state.counters["samples/s"] = benchmark::Counter(static_cast<double>(samples), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_GenerateConrod)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

static void BM_GenerateAndScoreConrod(benchmark::State& state) {
  const geom::Part part = geom::load_part(test::source_path("assets/parts/conrod/conrod.stl"), io::Units::kMillimetre);
  const auto skel = io::read_skeleton(test::source_path("assets/parts/conrod/skeleton.json"));
  const auto gripper = io::read_gripper(test::source_path("assets/grippers/parallel_jaw_50.json"));
  grasp::GenerateOptions o;
  o.threads = 2;
  for (auto _ : state) {
    auto set = grasp::generate_grasps(part, skel, gripper, core::Params{}, o);
    grasp::score_grasps(set, core::Params{}, o);
    benchmark::DoNotOptimize(set);
  }
}
BENCHMARK(BM_GenerateAndScoreConrod)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

BENCHMARK_MAIN();
