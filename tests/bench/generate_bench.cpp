// Benchmarks of the offline stage on the bundled con-rod (run by hand or by scripts/bench; never by ctest).
#include <benchmark/benchmark.h>

#include <random>

#include "pinch/describe/gripper_file.h"
#include "pinch/geom/conrod.h"
#include "pinch/geom/messy_variants.h"
#include "pinch/geom/triangle_index.h"
#include "pinch/geom/weld.h"
#include "pinch/grasp/contact_patch.h"
#include "pinch/grasp/contacts.h"
#include "pinch/grasp/generate.h"
#include "pinch/grasp/hold_probability.h"
#include "pinch/grasp/load_resistance.h"
#include "pinch/grasp/score.h"
#include "pinch/io/json_files.h"
#include "support/test_paths.h"

using namespace pinch;

static void BM_GenerateConrod(benchmark::State& state) {
  const geom::Part part = geom::load_part(test::source_path("assets/parts/conrod/conrod.stl"), io::Units::kMillimetre);
  const auto skel = io::read_skeleton(test::source_path("assets/parts/conrod/skeleton.json"));
  const auto gripper = describe::read_gripper_file(test::source_path("assets/grippers/parallel_jaw_50.json"));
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

// The whole offline stage on 2 threads (#7: at most 1 s with Table I's parameters), with its phases as counters
// (seconds; collision, slicing, contacts and quality are summed over both threads). Arg: delta_d in tenths of a mm,
// so 30 is Table I's 3 mm and each halving of delta_d gives about 8x the samples (d, theta and phi all halve).
static void BM_GenerateAndScoreConrod(benchmark::State& state) {
  const geom::Part part = geom::load_part(test::source_path("assets/parts/conrod/conrod.stl"), io::Units::kMillimetre);
  const auto skel = io::read_skeleton(test::source_path("assets/parts/conrod/skeleton.json"));
  const auto gripper = describe::read_gripper_file(test::source_path("assets/grippers/parallel_jaw_50.json"));
  grasp::GenerateOptions o;
  o.threads = 2;
  core::Params params;
  params.delta_d = static_cast<double>(state.range(0)) / 10.0;
  grasp::PhaseTimes t;
  std::size_t samples = 0;
  for (auto _ : state) {
    t = {};  // the phases of the last run are reported
    auto set = grasp::generate_grasps(part, skel, gripper, params, o, &t);
    grasp::score_grasps(set, params, o, &t);
    samples = set.samples.size();
    benchmark::DoNotOptimize(set);
  }
  state.counters["samples"] = static_cast<double>(samples);
  state.counters["collision_s"] = t.collision;
  state.counters["slicing_s"] = t.slicing;
  state.counters["contacts_s"] = t.contacts;
  state.counters["quality_s"] = t.quality;
  state.counters["robustness_s"] = t.robustness;
}
BENCHMARK(BM_GenerateAndScoreConrod)->Arg(120)->Arg(60)->Arg(30)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);
BENCHMARK(BM_GenerateAndScoreConrod)->Arg(15)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

// The whole offline stage with each gripper of assets/grippers (a mesh hand should cost at most twice the box), on 2
// threads with Table I's parameters. Arg: 0 box, 1 Franka hand, 2 Schunk WSG 50, 3 Robotiq 2F-85.
static void BM_GenerateConrodWithHand(benchmark::State& state) {
  static const char* files[] = {"parallel_jaw_50", "franka_hand", "schunk_wsg_50", "robotiq_2f_85"};
  const geom::Part part = geom::load_part(test::source_path("assets/parts/conrod/conrod.stl"), io::Units::kMillimetre);
  const auto skel = io::read_skeleton(test::source_path("assets/parts/conrod/skeleton.json"));
  const auto gripper = describe::read_gripper_file(test::source_path(std::string("assets/grippers/") + files[state.range(0)] + ".json"));
  grasp::GenerateOptions o;
  o.threads = 2;
  grasp::PhaseTimes t;
  for (auto _ : state) {
    t = {};
    auto set = grasp::generate_grasps(part, skel, gripper, core::Params{}, o, &t);
    grasp::score_grasps(set, core::Params{}, o, &t);
    benchmark::DoNotOptimize(set);
  }
  state.SetLabel(files[state.range(0)]);
  state.counters["collision_s"] = t.collision;
}
BENCHMARK(BM_GenerateConrodWithHand)->DenseRange(0, 3)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);

// What λ adds to scoring: the closed form for every sample with contacts of the Table I set, one thread (the
// share of BM_GenerateAndScoreConrod/30 it is, is the load measure's cost in `pinch generate`).
static void BM_LoadResistanceConrodSet(benchmark::State& state) {
  const geom::Part part = geom::load_part(test::source_path("assets/parts/conrod/conrod.stl"), io::Units::kMillimetre);
  const auto gripper = describe::read_gripper_file(test::source_path("assets/grippers/parallel_jaw_50.json"));
  auto set = grasp::generate_grasps(part, io::read_skeleton(test::source_path("assets/parts/conrod/skeleton.json")), gripper,
                                    core::Params{});
  const grasp::LoadModel model = grasp::load_model(set, core::Params{});
  double sum = 0.0;
  for (auto _ : state)
    for (const auto& g : set.samples)
      if (g.status == core::GraspStatus::kContacts)
        sum += grasp::load_resistance(set.contacts.data() + g.contact_begin, g.contact_count, g.pose, {},
                                      grasp::straight_down_gravity(g.pose), model).lambda;
  benchmark::DoNotOptimize(sum);
  state.counters["with_contacts"] = static_cast<double>(set.count(core::GraspStatus::kContacts));
}
BENCHMARK(BM_LoadResistanceConrodSet)->Unit(benchmark::kMillisecond)->UseRealTime();

// p_hold with 100 draws over the CAD (0) or scan-like (1) con-rod's robust set (Table I), 2 threads.
static void BM_HoldProbabilityConrod100Draws(benchmark::State& state) {
  const std::string file = state.range(0) ? "assets/parts/conrod/conrod_scan.stl" : "assets/parts/conrod/conrod.stl";
  const geom::Part part = geom::load_part(test::source_path(file), io::Units::kMillimetre);
  const auto gripper = describe::read_gripper_file(test::source_path("assets/grippers/parallel_jaw_50.json"));
  core::Params params;
  auto set = grasp::generate_grasps(part, io::read_skeleton(test::source_path("assets/parts/conrod/skeleton.json")), gripper,
                                    params);
  grasp::score_grasps(set, params);
  params.draws = 100;
  grasp::GenerateOptions o;
  o.threads = 2;
  for (auto _ : state) benchmark::DoNotOptimize(grasp::hold_probability(part, gripper, params, set, o));
  state.counters["robust"] = static_cast<double>(set.scores.count(core::GraspScores::kRobust));
}
BENCHMARK(BM_HoldProbabilityConrod100Draws)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

// lambda_patch (every robust grasp's pad patches, then λ over them) of the scan-like con-rod's Table I set, on 1 or 2
// threads: on a scan the pads look at a few clusters of the many triangles within their reach
static void BM_LambdaPatchScanConrod(benchmark::State& state) {
  const geom::Part part = geom::load_part(test::source_path("assets/parts/conrod/conrod_scan.stl"), io::Units::kMillimetre);
  const auto gripper = describe::read_gripper_file(test::source_path("assets/grippers/parallel_jaw_50.json"));
  const core::Params params;
  auto set = grasp::generate_grasps(part, io::read_skeleton(test::source_path("assets/parts/conrod/skeleton.json")), gripper,
                                    params);
  grasp::score_grasps(set, params);
  for (auto _ : state) benchmark::DoNotOptimize(grasp::lambda_patch(part, gripper, params, set, static_cast<int>(state.range(0))));
  state.counters["robust"] = static_cast<double>(set.scores.count(core::GraspScores::kRobust));
}
BENCHMARK(BM_LambdaPatchScanConrod)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

// contacts_at on a fine scanner's export (the scan-like con-rod cut in sixteen, 1.15M triangles): one section a
// query through the triangle index, as the pile's loads and p_hold's draws make them
static void BM_ContactsAtDenseScan(benchmark::State& state) {
  const core::Mesh mesh = geom::weld(geom::subdivided(geom::make_scanned_conrod_mesh({}, {}), 2)).mesh;
  const geom::TriangleIndex index(mesh);
  const auto gripper = describe::read_gripper_file(test::source_path("assets/grippers/parallel_jaw_50.json"));
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> y(10, 110), u(-1, 1);
  std::vector<Eigen::Isometry3d> poses(200, Eigen::Isometry3d::Identity());
  for (auto& T : poses) {
    T.linear() = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized().toRotationMatrix();
    T.translation() = Eigen::Vector3d(0, y(rng), 0);
  }
  std::vector<geom::SectionSegment> section;
  std::vector<core::Contact> contacts;
  for (auto _ : state)
    for (const auto& T : poses) benchmark::DoNotOptimize(grasp::contacts_at(index, gripper, T, core::Params{}.epsilon, section, contacts));
  state.counters["queries/s"] = benchmark::Counter(static_cast<double>(poses.size()), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_ContactsAtDenseScan)->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();
