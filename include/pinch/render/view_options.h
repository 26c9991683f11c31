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
enum class GlyphFilter { kAll, kFeasible, kStable, kRobust, kTop };
inline constexpr std::array<const char*, 5> kGlyphFilterNames{"all", "feasible", "stable", "robust", "top"};

/// The measure glyph size and colour follow: stability q, robustness r or Q = q̂^α·r̂.
enum class ColourBy { kStability, kRobustness, kQuality };
inline constexpr std::array<const char*, 3> kColourByNames{"q", "r", "Q"};

/// Where the camera looks from: a standard direction fitted to the scene, or the scene's own camera (in the studio:
/// the current direction, fitted again).
enum class ViewDirection { kIso, kTop, kFront, kCamera };
inline constexpr std::array<const char*, 4> kViewDirectionNames{"iso", "top", "front", "camera"};

inline const char* name(ViewDirection v) { return kViewDirectionNames[static_cast<int>(v)]; }
inline const char* name(GlyphFilter f) { return kGlyphFilterNames[static_cast<int>(f)]; }
inline const char* name(ColourBy c) { return kColourByNames[static_cast<int>(c)]; }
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

/// q, r or Q of sample `i` of scored `scores`.
double measure(const core::GraspScores& scores, std::size_t i, ColourBy by);

}  // namespace pinch::render
