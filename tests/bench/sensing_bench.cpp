// Benchmarks of sensed piles on a 25-part pile of the CAD con-rod seen by the D435 overhead: one 1280 × 720 depth
// frame with Dex-Net's noise, the pose estimation of the pile, and a sensed evaluation end to end.
#include <benchmark/benchmark.h>

#include "pinch/bin_picking/pile.h"
#include "pinch/describe/gripper_file.h"
#include "pinch/geom/part.h"
#include "pinch/grasp/generate.h"
#include "pinch/grasp/score.h"
#include "pinch/grasp/select.h"
#include "pinch/io/json_files.h"
#include "pinch/sensing/sensed_rating.h"
#include "support/test_paths.h"

using namespace pinch;

namespace {
struct Fixture {
  geom::Part part = geom::load_part(test::source_path("assets/parts/conrod/conrod.stl"), io::Units::kMillimetre);
  core::Skeleton skeleton = io::read_skeleton(test::source_path("assets/parts/conrod/skeleton.json"));
  core::Pile pile = bin_picking::simulate_pile(part.mesh, skeleton, part.report.centre_of_mass, core::PileSpec{});
  sensing::DepthCamera camera = sensing::read_camera(test::source_path("assets/cameras/d435_overhead.json"));
};
Fixture& fixture() {
  static Fixture f;
  return f;
}
}  // namespace

static void BM_DepthFrameWithNoise(benchmark::State& state) {
  Fixture& f = fixture();
  sensing::DepthRenderer renderer(f.camera.width, f.camera.height);
  for (auto _ : state) {
    sensing::DepthFrame frame = renderer.render(f.camera, {&f.part.mesh, f.pile.poses, {}});
    sensing::add_noise(frame, f.camera, sensing::NoiseModel::kDexNet, 1);
    benchmark::DoNotOptimize(frame.depth_mm.data());
  }
}
BENCHMARK(BM_DepthFrameWithNoise)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(10);

static void BM_PoseEstimationPile25(benchmark::State& state) {
  Fixture& f = fixture();
  sensing::DepthRenderer renderer(f.camera.width, f.camera.height);
  const sensing::DepthFrame frame = renderer.render(f.camera, {&f.part.mesh, f.pile.poses, {}});
  std::size_t accepted = 0;
  for (auto _ : state) {
    const sensing::Estimation e = sensing::estimate_poses(f.part.mesh, frame, f.camera, {});
    accepted = std::count_if(e.estimates.begin(), e.estimates.end(), [](const auto& x) { return x.accepted; });
  }
  state.counters["accepted"] = static_cast<double>(accepted);
}
BENCHMARK(BM_PoseEstimationPile25)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

static void BM_SensedEvaluation(benchmark::State& state) {
  Fixture& f = fixture();
  const core::GripperSpec gripper = describe::read_gripper_file(test::source_path("assets/grippers/parallel_jaw_50.json"));
  core::GraspSet set = grasp::generate_grasps(f.part, f.skeleton, gripper, core::Params{});
  grasp::score_grasps(set, core::Params{});
  std::vector<Eigen::Isometry3d> g;
  for (std::size_t i : grasp::top_by_quality(set, 10.0)) g.push_back(set.samples[i].pose);
  sensing::Sensor sensor(f.camera, f.part.mesh);
  int options = 0;
  for (auto _ : state) {
    const sensing::SensedPile s = sensor.sense(f.pile, {});
    options = sensing::rate_sensed(f.part.mesh, s, f.pile, gripper, g, {}).sensed.valid_options();
  }
  state.counters["options"] = options;
}
BENCHMARK(BM_SensedEvaluation)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);
