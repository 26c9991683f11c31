// Names of the scene's display options and the rule for which samples a glyph filter shows.
#include "pinch/render/view_options.h"

#include <cctype>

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
std::optional<ColourBy> parse_colour_by(const std::string& text) {
  if (text.empty() || text.size() > 64) return std::nullopt;
  for (char c : text)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-') return std::nullopt;
  return text;
}
std::string expected_glyph_filters() { return expected(kGlyphFilterNames); }
std::string expected_colour_by() { return "expected a measure's name: q, r, Q, lambda, p_hold or a registered one"; }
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
      case GlyphFilter::kHolds: shown[i] = i < sc.lambda.size() && sc.lambda[i] >= 1.0; break;
    }
  }
  return shown;
}

double measure(const core::GraspScores& scores, std::size_t i, const ColourBy& by) {
  const std::vector<double>* v = scores.values(by);
  return v ? (*v)[i] : 1.0;
}

}  // namespace pinch::render
