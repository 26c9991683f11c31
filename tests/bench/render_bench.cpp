// Benchmarks of headless rendering: one 1280x720 OSMesa frame of the con-rod with its robust (or all) glyphs.
#include <benchmark/benchmark.h>

#include "pinch/describe/gripper_file.h"
#include "pinch/geom/part.h"
#include "pinch/grasp/generate.h"
#include "pinch/grasp/score.h"
#include "pinch/io/grasp_db.h"
#include "pinch/io/json_files.h"
#include "pinch/render/renderer.h"
#include "pinch/render/scene.h"
#include "pinch/scene/scene_file.h"
#include "support/test_paths.h"

using namespace pinch;

namespace {
// the CAD con-rod's scored database, written once
const std::string& conrod_db() {
  static const std::string path = [] {
    const geom::Part part = geom::load_part(test::source_path("assets/parts/conrod/conrod.stl"), io::Units::kMillimetre);
    const core::Skeleton skeleton = io::read_skeleton(test::source_path("assets/parts/conrod/skeleton.json"));
    const core::GripperSpec gripper = describe::read_gripper_file(test::source_path("assets/grippers/parallel_jaw_50.json"));
    core::GraspSet set = grasp::generate_grasps(part, skeleton, gripper, core::Params{});
    grasp::score_grasps(set, core::Params{});
    io::record_inputs(set, "mm", skeleton, gripper, core::Params{});  // as pinch generate does before it writes
    const std::string p = test::temp_dir() + "/conrod.h5";
    io::write_grasp_db(p, set);
    return p;
  }();
  return path;
}

void render_frames(benchmark::State& state, const std::string& filter) {
  render::Scene s;
  s.part = test::source_path("assets/parts/conrod/conrod.stl");
  s.units = "mm";
  s.skeleton = test::source_path("assets/parts/conrod/skeleton.json");
  s.grasps = conrod_db();
  s.filter = *render::parse_glyph_filter(filter);
  s.part_alpha = 0.35;
  const render::DrawList list = scene::load_and_build(s);
  auto ctx = render::make_osmesa_context(1280, 720);
  render::Renderer r(*ctx);
  for (auto _ : state) {
    r.draw(list);
    benchmark::DoNotOptimize(r.read_pixels());
  }
  std::size_t instances = 0;
  for (const auto& m : list.meshes) instances += m.instance_poses.size();
  state.counters["instances"] = static_cast<double>(instances);
}
}  // namespace

static void BM_RenderConrodRobustGlyphs(benchmark::State& state) { render_frames(state, "robust"); }
BENCHMARK(BM_RenderConrodRobustGlyphs)->Unit(benchmark::kMillisecond)->UseRealTime();
static void BM_RenderConrodAllGlyphs(benchmark::State& state) { render_frames(state, "all"); }
BENCHMARK(BM_RenderConrodAllGlyphs)->Unit(benchmark::kMillisecond)->UseRealTime();

// The floor of a headless frame: clearing 1280x720 and finishing, nothing drawn (llvmpipe's own cost)
static void BM_RenderEmptyFrame(benchmark::State& state) {
  auto ctx = render::make_osmesa_context(1280, 720);
  render::Renderer r(*ctx);
  const render::DrawList list;
  for (auto _ : state) {
    r.draw(list);
    r.finish();
  }
}
BENCHMARK(BM_RenderEmptyFrame)->Unit(benchmark::kMillisecond)->UseRealTime();
