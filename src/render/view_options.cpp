// Names of the scene's display options and the rule for which samples a glyph filter shows.
#include "pinch/render/view_options.h"

namespace pinch::render {
namespace {

template <class Enum, std::size_t N>
std::optional<Enum> parse(const std::array<const char*, N>& names, const std::string& text) {
  for (std::size_t k = 0; k < N; ++k)
    if (text == names[k]) return static_cast<Enum>(k);
  return std::nullopt;
}

template <std::size_t N>
std::string expected(const std::array<const char*, N>& names) {
  std::string s = "expected ";
  for (std::size_t k = 0; k < N; ++k) s += std::string(k == 0 ? "" : k + 1 == N ? " or " : ", ") + names[k];
  return s;
}

}  // namespace

std::optional<GlyphFilter> parse_glyph_filter(const std::string& text) { return parse<GlyphFilter>(kGlyphFilterNames, text); }
std::optional<ColourBy> parse_colour_by(const std::string& text) { return parse<ColourBy>(kColourByNames, text); }
std::string expected_glyph_filters() { return expected(kGlyphFilterNames); }
std::string expected_colour_by() { return expected(kColourByNames); }
std::optional<ViewDirection> parse_view_direction(const std::string& text) {
  return parse<ViewDirection>(kViewDirectionNames, text);
}
std::string expected_view_directions() { return expected(kViewDirectionNames); }

std::vector<bool> shown_samples(const core::GraspSet& set, GlyphFilter filter, double top_percent) {
  const std::size_t n = set.samples.size();
  const core::GraspScores& sc = set.scores;
  std::vector<bool> shown(n, false);
  if (filter == GlyphFilter::kTop) {
    if (sc.present())
      for (std::size_t i : core::top_by_quality(set, top_percent)) shown[i] = true;
    return shown;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint8_t flags = sc.present() ? sc.flags[i] : 0;
    switch (filter) {
      case GlyphFilter::kAll: shown[i] = true; break;
      case GlyphFilter::kFeasible: shown[i] = set.samples[i].status == core::GraspStatus::kContacts; break;
      case GlyphFilter::kStable: shown[i] = flags & core::GraspScores::kStable; break;
      case GlyphFilter::kRobust: shown[i] = flags & core::GraspScores::kRobust; break;
      case GlyphFilter::kTop: break;
    }
  }
  return shown;
}

double measure(const core::GraspScores& scores, std::size_t i, ColourBy by) {
  return by == ColourBy::kStability ? scores.q[i] : by == ColourBy::kRobustness ? scores.r[i] : scores.Q[i];
}

}  // namespace pinch::render
