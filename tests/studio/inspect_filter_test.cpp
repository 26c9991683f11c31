// The studio's inspect click picks among the glyphs the scene shows, under every filter (the "top" one included).
#include <gtest/gtest.h>
#include <imgui.h>
#include <backends/imgui_impl_opengl3.h>

#include "pinch/grasp/generate.h"
#include "pinch/grasp/score.h"
#include "pinch/grasp/select.h"
#include "pinch/io/json_files.h"
#include "studio_app.h"
#include "support/test_paths.h"

using namespace pinch;

TEST(StudioInspect, AClickOnAShownGlyphInspectsItUnderEveryFilter) {
  auto ctx = render::make_osmesa_context(640, 400);
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;
  {
    studio::StudioApp app(*ctx, 640, 400);
    ImGui_ImplOpenGL3_Init("#version 330 core");
    app.open_part(test::source_path("assets/parts/conrod/conrod.stl"), "mm");
    app.editor.reset(io::read_skeleton(test::source_path("assets/parts/conrod/skeleton.json")));
    const core::Params params;  // Table I's: coarser steps leave the con-rod without robust grasps, and "top" empty
    core::GraspSet set = grasp::generate_grasps(*app.data.part, app.editor.skeleton(),
                                                io::read_gripper(test::source_path("assets/grippers/parallel_jaw_50.json")), params);
    grasp::score_grasps(set, params);
    const std::vector<std::size_t> top = grasp::top_by_quality(set, 10.0);
    ASSERT_FALSE(top.empty());
    const std::size_t best = top.front();
    app.data.database = std::move(set);
    studio::headless_frame(app, 640, 400);
    for (const char* filter : {"all", "feasible", "stable", "robust", "top"}) {
      SCOPED_TRACE(filter);
      app.scene.filter = filter;
      app.scene.top_percent = 10.0;
      const Eigen::Vector2d px = app.project(app.data.database->samples[best].pose.translation());
      app.inspect_at(px.x(), px.y());
      ASSERT_GE(app.scene.inspect, 0);
      // the glyph picked lies where the click was (another glyph at the same pixel may win; it is shown too)
      const Eigen::Vector2d at = app.project(app.data.database->samples[app.scene.inspect].pose.translation());
      EXPECT_LT((at - px).norm(), 10.0);
      if (std::string(filter) == "top") {
        EXPECT_NE(std::find(top.begin(), top.end(), static_cast<std::size_t>(app.scene.inspect)), top.end());
      }
    }
    ImGui_ImplOpenGL3_Shutdown();
  }
  ImGui::DestroyContext();
}
