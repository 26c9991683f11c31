// Benchmark of one pinch-studio frame (UI and scene) headless at 1280x720 with all of the con-rod's samples shown.
#include <benchmark/benchmark.h>
#include <imgui.h>
#include <backends/imgui_impl_opengl3.h>

#include "pinch/describe/gripper_file.h"
#include "pinch/grasp/generate.h"
#include "pinch/grasp/score.h"
#include "pinch/io/json_files.h"
#include "studio_app.h"
#include "support/headless_studio.h"
#include "support/test_paths.h"

using namespace pinch;

// every sample shown as a T glyph, the view moving every frame as while orbiting, resting (the kept scene image and
// the UI), or resting with the scene rebuilt and drawn every frame (a view option changed); `delta_d` sets the
// sample count
enum class View { kOrbiting, kResting, kRedrawn };
static void studio_frame_all_samples(benchmark::State& state, double delta_d, View view = View::kOrbiting) {
  test::HeadlessStudio studio(1280, 720);
  core::Params params;
  params.delta_d = delta_d;
  state.counters["samples"] = static_cast<double>(studio.generate(params));
  studio.app->session.scene.filter = render::GlyphFilter::kAll;
  auto frame = [&] {
    studio.frame();
    studio.app->viewport.finish();  // glFinish: the frame is drawn (a window would swap here; reading pixels back is not part of it)
  };
  frame();  // builds the draw list once
  for (auto _ : state) {
    if (view == View::kOrbiting) studio.app->viewport.camera.orbit(2.0, 0.0);
    if (view == View::kRedrawn) studio.app->session.touch();
    frame();
  }
  state.counters["drawn"] = static_cast<double>(studio.app->viewport.drawn_glyphs());
}
static void BM_StudioFrameAllSamples(benchmark::State& state) { studio_frame_all_samples(state, 3.0); }
BENCHMARK(BM_StudioFrameAllSamples)->Unit(benchmark::kMillisecond)->UseRealTime();

// A large scanned part's whole set, every sample shown: the CAD con-rod at delta_d = 1.3 mm has over 140,000 samples,
// as a power drill's scan has with Table I's parameters.
static void BM_StudioFrame140kSamples(benchmark::State& state) { studio_frame_all_samples(state, 1.3); }
BENCHMARK(BM_StudioFrame140kSamples)->Unit(benchmark::kMillisecond)->UseRealTime();
// the same view at rest: all 146,970 glyphs in the kept image; and drawn again every frame, as when it comes to rest
static void BM_StudioFrame140kSamplesResting(benchmark::State& state) { studio_frame_all_samples(state, 1.3, View::kResting); }
BENCHMARK(BM_StudioFrame140kSamplesResting)->Unit(benchmark::kMillisecond)->UseRealTime();
static void BM_StudioFrame140kSamplesRedrawn(benchmark::State& state) { studio_frame_all_samples(state, 1.3, View::kRedrawn); }
BENCHMARK(BM_StudioFrame140kSamplesRedrawn)->Unit(benchmark::kMillisecond)->UseRealTime();

// UI latency while generation runs: frames drawn (robust glyphs of the previous set shown) while the worker
// generates and scores the con-rod with Table I's parameters on the other core
static void BM_StudioFrameWhileGenerating(benchmark::State& state) {
  auto ctx = render::make_osmesa_context(1280, 720);
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;
  studio::StudioApp app(*ctx, 1280, 720);
  ImGui_ImplOpenGL3_Init("#version 330 core");
  app.session.open_part(test::source_path("assets/parts/conrod/conrod.stl"), "mm");
  app.session.doc.gripper = describe::read_gripper_file(test::source_path("assets/grippers/parallel_jaw_50.json"));
  app.session.doc.editor.reset(io::read_skeleton(test::source_path("assets/parts/conrod/skeleton.json")));
  auto frame = [&] {
    studio::headless_frame(app, 1280, 720);
    benchmark::DoNotOptimize(app.viewport.screenshot());
  };
  frame();
  for (auto _ : state) {
    state.PauseTiming();
    if (!app.session.generating()) app.session.generate();
    state.ResumeTiming();
    app.viewport.camera.orbit(2.0, 0.0);
    frame();
  }
  app.session.wait_for_generation();
  ImGui_ImplOpenGL3_Shutdown();
  ImGui::DestroyContext();
}
BENCHMARK(BM_StudioFrameWhileGenerating)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(100);
