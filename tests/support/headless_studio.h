// A pinch-studio app drawn headless (OSMesa, ImGui) on the con-rod with its skeleton and a scored grasp database.
#pragma once
#include <imgui.h>
#include <backends/imgui_impl_opengl3.h>

#include <map>
#include <memory>

#include "pinch/describe/gripper_file.h"
#include "pinch/grasp/generate.h"
#include "pinch/grasp/score.h"
#include "pinch/io/json_files.h"
#include "studio_app.h"
#include "support/test_paths.h"

namespace pinch::test {

/// The contexts are made and torn down in the order ImGui and OpenGL need; `app` is ready to draw.
struct HeadlessStudio {
  std::unique_ptr<render::GlContext> ctx;
  std::unique_ptr<studio::StudioApp> app;
  int width, height;

  HeadlessStudio(int w, int h) : ctx(render::make_osmesa_context(w, h)), width(w), height(h) {
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;
    app = std::make_unique<studio::StudioApp>(*ctx, w, h);
    ImGui_ImplOpenGL3_Init("#version 330 core");
    app->session.open_part(source_path("assets/parts/conrod/conrod.stl"), "mm");
    app->session.doc.editor.reset(io::read_skeleton(source_path("assets/parts/conrod/skeleton.json")));
  }
  /// Generates and scores the con-rod with `params` into the app's database (once per delta_d in a process: a
  /// benchmark's repetitions share it); returns its sample count.
  std::size_t generate(const core::Params& params) {
    static std::map<double, core::GraspSet> made;
    auto it = made.find(params.delta_d);
    if (it == made.end()) {
      core::GraspSet set = grasp::generate_grasps(*app->session.doc.data.part, app->session.doc.editor.skeleton(),
                                                  describe::read_gripper_file(source_path("assets/grippers/parallel_jaw_50.json")), params);
      grasp::score_grasps(set, params);
      it = made.emplace(params.delta_d, std::move(set)).first;
    }
    app->session.doc.data.database = it->second;
    app->session.touch();
    return app->session.doc.data.database->samples.size();
  }
  void frame() { studio::headless_frame(*app, width, height); }
  ~HeadlessStudio() {
    ImGui_ImplOpenGL3_Shutdown();
    app.reset();
    ImGui::DestroyContext();
  }
};

}  // namespace pinch::test
