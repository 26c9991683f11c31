// The studio's inspect click picks among the glyphs the scene shows, under every filter (the "top" one included).
#include <gtest/gtest.h>

#include <algorithm>

#include "pinch/grasp/select.h"
#include "support/headless_studio.h"

using namespace pinch;

TEST(StudioInspect, AClickOnAShownGlyphInspectsItUnderEveryFilter) {
  test::HeadlessStudio studio(640, 400);
  studio::StudioApp& app = *studio.app;
  studio.generate(core::Params{});  // Table I's: coarser steps leave the con-rod without robust grasps, and "top" empty
  const std::vector<std::size_t> top = grasp::top_by_quality(*app.session.doc.data.database, 10.0);
  ASSERT_FALSE(top.empty());
  const std::size_t best = top.front();
  studio.frame();
  for (const char* filter : render::kGlyphFilterNames) {
    SCOPED_TRACE(filter);
    app.session.scene.filter = *render::parse_glyph_filter(filter);
    app.session.scene.top_percent = 10.0;
    const Eigen::Vector2d px = app.viewport.project(app.session.doc.data.database->samples[best].pose.translation());
    app.inspect_at(px.x(), px.y());
    ASSERT_GE(app.session.scene.inspect, 0);
    // the glyph picked lies where the click was (another glyph at the same pixel may win; it is shown too)
    const Eigen::Vector2d at = app.viewport.project(app.session.doc.data.database->samples[app.session.scene.inspect].pose.translation());
    EXPECT_LT((at - px).norm(), 10.0);
    if (app.session.scene.filter == render::GlyphFilter::kTop)
      EXPECT_NE(std::find(top.begin(), top.end(), static_cast<std::size_t>(app.session.scene.inspect)), top.end());
  }
}
