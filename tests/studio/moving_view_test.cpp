// While the view moves the studio draws a thinned set of line glyphs; at rest it draws every one.
#include <gtest/gtest.h>

#include "support/headless_studio.h"

using namespace pinch;

TEST(StudioMovingView, OrbitingDrawsEveryKthGlyphAndARestingViewDrawsThemAll) {
  test::HeadlessStudio studio(640, 400);
  studio::StudioApp& app = *studio.app;
  const std::size_t one = studio.generate(core::Params{});
  // four copies of Table I's set: more glyphs than the moving view's budget, without a fine (slow) generation
  core::GraspSet& set = *app.session.doc.data.database;
  const core::GraspSet copy = set;
  for (int k = 0; k < 3; ++k) {
    set.samples.insert(set.samples.end(), copy.samples.begin(), copy.samples.end());
    for (auto* v : {&set.scores.q, &set.scores.r, &set.scores.Q})
      v->insert(v->end(), v->begin(), v->begin() + static_cast<long>(one));
    set.scores.flags.insert(set.scores.flags.end(), copy.scores.flags.begin(), copy.scores.flags.end());
    set.scores.reason.insert(set.scores.reason.end(), copy.scores.reason.begin(), copy.scores.reason.end());
  }
  const std::size_t all = set.samples.size();
  ASSERT_GT(all, render::kGlyphsWhileMoving);
  app.session.scene.filter = render::GlyphFilter::kAll;
  app.session.touch();
  studio.frame();
  EXPECT_EQ(app.viewport.drawn_glyphs(), all);  // the first frame: nothing moved yet
  app.viewport.camera.orbit(5.0, 0.0);
  studio.frame();
  const std::size_t stride = (all + render::kGlyphsWhileMoving - 1) / render::kGlyphsWhileMoving;
  EXPECT_EQ(app.viewport.drawn_glyphs(), (all + stride - 1) / stride);
  EXPECT_LE(app.viewport.drawn_glyphs(), render::kGlyphsWhileMoving);
  app.viewport.camera.zoom(1.0);
  studio.frame();
  EXPECT_LE(app.viewport.drawn_glyphs(), render::kGlyphsWhileMoving);
  studio.frame();  // the view rests
  EXPECT_EQ(app.viewport.drawn_glyphs(), all);
}

TEST(StudioMovingView, AFrameThatChangesNothingShowsWhatARedrawShows) {
  test::HeadlessStudio studio(320, 200);
  studio.generate(core::Params{});
  for (int k = 0; k < 3; ++k) studio.frame();  // ImGui lays its windows out over the first frames
  const render::Image kept = studio.app->viewport.screenshot();
  studio.app->session.touch();  // the scene is built and drawn again
  studio.frame();
  const render::Image redrawn = studio.app->viewport.screenshot();
  EXPECT_EQ(kept.rgba, redrawn.rgba);
  studio.app->viewport.camera.orbit(30.0, 0.0);
  studio.frame();
  const render::Image moving = studio.app->viewport.screenshot();  // drawn fast: no multisampling, no shadows
  EXPECT_NE(moving.rgba, redrawn.rgba);
  // the first resting frame after a move draws the new view in full, not the image kept from before the move
  studio.frame();
  const render::Image rested = studio.app->viewport.screenshot();
  EXPECT_NE(rested.rgba, redrawn.rgba);
  EXPECT_NE(rested.rgba, moving.rgba) << "a view at rest is drawn in full quality";
  studio.app->session.touch();
  studio.frame();
  EXPECT_EQ(studio.app->viewport.screenshot().rgba, rested.rgba);
}
