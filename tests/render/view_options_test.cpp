// The display options' names round-trip, and a filter shows exactly the samples its rule names.
#include <gtest/gtest.h>

#include "pinch/render/view_options.h"

using namespace pinch;
using render::GlyphFilter;

TEST(ViewOptions, NamesRoundTripAndAnUnknownNameIsRefused) {
  for (const char* n : render::kGlyphFilterNames) EXPECT_STREQ(render::name(*render::parse_glyph_filter(n)), n);
  for (const char* n : {"q", "r", "Q", "lambda", "p_hold"}) EXPECT_STREQ(render::name(*render::parse_colour_by(n)), n);
  EXPECT_FALSE(render::parse_glyph_filter("Robust"));
  EXPECT_FALSE(render::parse_colour_by("q r"));
  EXPECT_FALSE(render::parse_colour_by(""));
  EXPECT_EQ(render::expected_glyph_filters(), "expected all, feasible, stable, robust, top or holds");
}

TEST(ViewOptions, EachFilterShowsTheSamplesItsRuleNames) {
  // six samples: 0 collides, 1 feasible only, 2 stable, 3..5 robust with Q 0.2, 0.9, 0.5
  core::GraspSet set;
  set.samples.resize(6);
  for (std::size_t i = 1; i < 6; ++i) set.samples[i].status = core::GraspStatus::kContacts;
  set.scores.q = {0, 0, 0.1, 0.2, 0.3, 0.4};
  set.scores.r = {0, 0, 0, 1, 2, 3};
  set.scores.Q = {0, 0, 0, 0.2, 0.9, 0.5};
  const std::uint8_t s = core::GraspScores::kStable, r = core::GraspScores::kRobust;
  set.scores.flags = {0, 0, s, std::uint8_t(s | r), std::uint8_t(s | r), std::uint8_t(s | r)};
  set.scores.reason.assign(6, 0);
  auto shown = [&](GlyphFilter f, double top = 10.0) { return render::shown_samples(set, f, top); };
  EXPECT_EQ(shown(GlyphFilter::kAll), std::vector<bool>(6, true));
  EXPECT_EQ(shown(GlyphFilter::kFeasible), (std::vector<bool>{false, true, true, true, true, true}));
  EXPECT_EQ(shown(GlyphFilter::kStable), (std::vector<bool>{false, false, true, true, true, true}));
  EXPECT_EQ(shown(GlyphFilter::kRobust), (std::vector<bool>{false, false, false, true, true, true}));
  // top 10 % of 3 robust: at least one, the best by Q; 67 %: the best two
  EXPECT_EQ(shown(GlyphFilter::kTop), (std::vector<bool>{false, false, false, false, true, false}));
  EXPECT_EQ(shown(GlyphFilter::kTop, 67.0), (std::vector<bool>{false, false, false, false, true, true}));
  EXPECT_DOUBLE_EQ(render::measure(set.scores, 4, render::ColourBy("r")), 2.0);
  EXPECT_DOUBLE_EQ(render::measure(set.scores, 4, render::ColourBy("no_such_measure")), 1.0);
  set.scores.lambda = {0, 0, 0.5, 1.0, 3.0, 0.9};
  EXPECT_EQ(shown(GlyphFilter::kHolds), (std::vector<bool>{false, false, false, true, true, false}));
  // an unscored set: nothing is stable or robust
  set.scores = {};
  EXPECT_EQ(shown(GlyphFilter::kRobust), std::vector<bool>(6, false));
  EXPECT_EQ(shown(GlyphFilter::kTop), std::vector<bool>(6, false));
}
