// Benchmarks of repair on import: an assembly whose many shells cross one another, united on load.
#include <benchmark/benchmark.h>

#include <cmath>

#include "pinch/geom/part.h"
#include "support/test_paths.h"

using namespace pinch;

// a 4,096-sided cylinder (r 50, h 100 mm) with 200 boxes of 6 mm through its wall, each crossing it and its
// neighbours: one group of 201 shells, united in pairs, then pairs in pairs
static void BM_UniteCrossingShells(benchmark::State& state) {
  core::Mesh m = test::cylinder_mesh(50.0, 100.0, 4096);
  for (int k = 0; k < 200; ++k) {
    const double a = 2.0 * M_PI * k / 200.0, z = -40.0 + 80.0 * (k % 10) / 9.0;
    const core::Mesh b = test::box_mesh({50.0 * std::cos(a), 50.0 * std::sin(a), z}, Eigen::Vector3d::Constant(6.0));
    const int base = static_cast<int>(m.vertices.size());
    m.vertices.insert(m.vertices.end(), b.vertices.begin(), b.vertices.end());
    for (const auto& t : b.triangles) m.triangles.push_back(t + Eigen::Vector3i::Constant(base));
  }
  int united = 0;
  for (auto _ : state) {
    const geom::Part p = geom::make_part(m, "assembly");
    united = p.repair.united_shells;
    benchmark::DoNotOptimize(p.report.volume);
  }
  state.SetLabel(std::to_string(m.triangles.size()) + " triangles, " + std::to_string(united) + " shells united");
}
BENCHMARK(BM_UniteCrossingShells)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);
