// Benchmarks of the quality stage alone on the con-rod's real contact sets: exact support method against full qhull.
#include <benchmark/benchmark.h>

#include "pinch/describe/gripper_file.h"
#include "pinch/grasp/generate.h"
#include "pinch/grasp/quality.h"
#include "pinch/io/json_files.h"
#include "support/test_paths.h"

using namespace pinch;

namespace {
// every 20th con-rod sample with contacts (Table I parameters): about 320 real wrench sets
const std::vector<std::vector<grasp::Wrench>>& conrod_wrench_sets() {
  static const auto sets = [] {
    const geom::Part part = geom::load_part(test::source_path("assets/parts/conrod/conrod.stl"), io::Units::kMillimetre);
    const auto set = grasp::generate_grasps(part, io::read_skeleton(test::source_path("assets/parts/conrod/skeleton.json")),
                                            describe::read_gripper_file(test::source_path("assets/grippers/parallel_jaw_50.json")),
                                            core::Params{});
    std::vector<std::vector<grasp::Wrench>> out;
    grasp::QualityModel m{0.5, 8, set.max_radius, set.centre_of_mass};
    std::size_t k = 0;
    for (const auto& g : set.samples) {
      if (g.status != core::GraspStatus::kContacts || k++ % 20) continue;
      m.tangent_reference = g.pose.linear().col(2);
      out.push_back(grasp::contact_wrenches(set.contacts.data() + g.contact_begin, g.contact_count, m));
    }
    return out;
  }();
  return sets;
}

template <grasp::Quality (*Method)(const std::vector<grasp::Wrench>&)>
void BM_Epsilon(benchmark::State& state) {
  const auto& sets = conrod_wrench_sets();
  for (auto _ : state)
    for (const auto& w : sets) benchmark::DoNotOptimize(Method(w));
  state.counters["grasps"] = static_cast<double>(sets.size());
  const auto c = grasp::epsilon_support_counts();
  if (c.calls) state.counters["fallback%"] = 100.0 * double(c.fallbacks) / double(c.calls);
  state.counters["grasps/s"] = benchmark::Counter(static_cast<double>(sets.size()), benchmark::Counter::kIsIterationInvariantRate);
}
}  // namespace

BENCHMARK(BM_Epsilon<grasp::epsilon_support>)->Name("BM_EpsilonSupport")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Epsilon<grasp::epsilon_qhull>)->Name("BM_EpsilonQhull")->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
