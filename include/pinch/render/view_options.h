// The scene's typed display options (which glyphs, coloured by what), their names in files, on the command line and
// in the studio, and the one rule for which samples a filter shows.
#pragma once
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "pinch/core/grasp_set.h"

namespace pinch::render {

/// Which samples of a database are drawn: every one, feasible (contacts), stable (q > 0), robust, or the "top"
/// share of the robust ones by Q (the rule of `pinch select --top P%`).
/// Which samples get a glyph; "holds": λ >= 1 for a straight-down pick (load_resistance.h).
enum class GlyphFilter { kAll, kFeasible, kStable, kRobust, kTop, kHolds };
inline constexpr std::array<const char*, 6> kGlyphFilterNames{"all", "feasible", "stable", "robust", "top", "holds"};

/// The measure glyph size and colour follow, by its name in the measure registry (grasp/measures.h): q, r, Q,
/// lambda, p_hold or a registered one. A set without that measure draws every glyph at full size.
using ColourBy = std::string;

/// Where the camera looks from: a standard direction fitted to the scene, or the scene's own camera (in the studio:
/// the current direction, fitted again).
enum class ViewDirection { kIso, kTop, kFront, kCamera };
inline constexpr std::array<const char*, 4> kViewDirectionNames{"iso", "top", "front", "camera"};

inline const char* name(ViewDirection v) { return kViewDirectionNames[static_cast<int>(v)]; }
inline const char* name(GlyphFilter f) { return kGlyphFilterNames[static_cast<int>(f)]; }
inline const char* name(const ColourBy& c) { return c.c_str(); }
/// The option named `text`, or nothing (the caller's error names its file and field).
std::optional<GlyphFilter> parse_glyph_filter(const std::string& text);
std::optional<ColourBy> parse_colour_by(const std::string& text);
std::optional<ViewDirection> parse_view_direction(const std::string& text);
/// "expected all, feasible, stable, robust or top": for errors.
std::string expected_glyph_filters();
std::string expected_colour_by();
std::string expected_view_directions();

/// Per sample of `set`, whether `filter` shows it (`top_percent` for kTop); unscored sets show only under kAll and
/// kFeasible. The scene's glyphs and the studio's inspect click both use it.
std::vector<bool> shown_samples(const core::GraspSet& set, GlyphFilter filter, double top_percent);

/// The named measure of sample `i` of scored `scores`; 1 when the set has no such measure.
double measure(const core::GraspScores& scores, std::size_t i, const ColourBy& by);

}  // namespace pinch::render
