// Benchmarks on real parts: the true-mesh interpenetration of a 25-part pile of a 20,000-triangle part, the
// whole pile, and generation with the suggested skeleton. The parts are read from ../shared/parts/real.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "pinch/describe/gripper_file.h"
#include "pinch/bin_picking/pile.h"
#include "pinch/geom/part.h"
#include "pinch/geom/skeleton_suggestion.h"
#include "pinch/grasp/generate.h"
#include "pinch/grasp/score.h"
#include "pinch/io/json_files.h"
#include "support/test_paths.h"

using namespace pinch;

namespace {
const char* const kParts[] = {"gear_small_factory.obj", "bolt_m12_factory.obj", "bracket_wrs.stl", "housing_cap_wrs.stl",
                              "plate_featuretype_trimesh.stl", "conrod_ariac.stl", "shaft_d_wrs.stl", "regulator_ariac.stl"};
struct RealPart {
  geom::Part part;
  core::Skeleton skeleton;
};
const RealPart* real_part(int k) {
  static std::vector<std::unique_ptr<RealPart>> cache(std::size(kParts));
  if (!std::filesystem::exists(test::shared_path("parts/real/SOURCES.md"))) return nullptr;
  if (!cache[k]) {
    auto p = std::make_unique<RealPart>();
    p->part = geom::load_part(test::shared_path(std::string("parts/real/") + kParts[k]), io::Units::kAuto);
    p->skeleton = geom::suggest_skeleton(p->part).skeleton;
    cache[k] = std::move(p);
  }
  return cache[k].get();
}
}  // namespace

// the gear (20,524 triangles): its 25-part pile, seed 1, measured again and again
static void BM_MeasurePenetrationRealPile(benchmark::State& state) {
  const RealPart* g = real_part(0);
  if (!g) return state.SkipWithError("../shared/parts/real not present");
  core::PileSpec spec;
  const core::Pile pile = bin_picking::simulate_pile(g->part.solid(), g->skeleton, g->part.report.centre_of_mass, spec);
  for (auto _ : state) {
    core::Pile p = pile;
    bin_picking::measure_penetration(g->part.solid(), p);
    benchmark::DoNotOptimize(p.max_penetration);
  }
  state.counters["triangles"] = static_cast<double>(g->part.solid().triangles.size());
}
BENCHMARK(BM_MeasurePenetrationRealPile)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);

// simulation and measurement together: what `pinch pile` does after loading
static void BM_PileRealPart(benchmark::State& state) {
  const RealPart* g = real_part(static_cast<int>(state.range(0)));
  if (!g) return state.SkipWithError("../shared/parts/real not present");
  core::PileSpec spec;
  for (auto _ : state) {
    const bin_picking::PileModel model(g->part.solid(), g->skeleton, g->part.report.centre_of_mass);
    core::Pile p = bin_picking::simulate_pile(model, spec);
    bin_picking::measure_penetration(model, p);
    benchmark::DoNotOptimize(p.max_penetration);
    state.counters["deepest_mm"] = p.max_penetration;
  }
  state.SetLabel(kParts[state.range(0)]);
}
BENCHMARK(BM_PileRealPart)->DenseRange(0, 7)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

// generation and scoring with the suggested skeleton and Table I's parameters, on 2 threads
static void BM_GenerateRealPart(benchmark::State& state) {
  const RealPart* g = real_part(static_cast<int>(state.range(0)));
  if (!g) return state.SkipWithError("../shared/parts/real not present");
  const core::GripperSpec gripper = describe::read_gripper_file(test::source_path("assets/grippers/parallel_jaw_50.json"));
  grasp::GenerateOptions o;
  o.threads = 2;
  for (auto _ : state) {
    try {
      core::GraspSet set = grasp::generate_grasps(g->part, g->skeleton, gripper, core::Params{}, o);
      grasp::score_grasps(set, core::Params{}, o);
      benchmark::DoNotOptimize(set.scores.q.data());
    } catch (const std::exception&) {  // the regulator: nowhere to close
    }
  }
  state.SetLabel(kParts[state.range(0)]);
}
BENCHMARK(BM_GenerateRealPart)->DenseRange(0, 7)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
