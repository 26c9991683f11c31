// A pile's parameters as parameter tables (param_table.h): the pile file, pinch pile's flags and the part count of
// every verb that drops piles read them.
#pragma once
#include <array>

#include "pinch/core/param_table.h"
#include "pinch/core/pile.h"

namespace pinch::core {

/// The part count of a pile: its file, the verbs that drop piles and the batch manifest.
inline constexpr IntParam kPileCount{"count", "parts", 1, kMaxPileParts, false, "parts in the pile"};

/// How the parts are dropped (mm); defaults: PileSpec's initialisers.
inline constexpr std::array<ParamRow<PileSpec>, 2> kPileParams{{
    {{"drop_radius", nullptr, "drop radius", "mm", 0.0, 1e5, false, "drop centres uniform in a disc of this radius about the world origin"},
     &PileSpec::drop_radius},
    {{"drop_clearance", nullptr, "drop clearance", "mm", 0.0, 1e5, false, "each part starts this far above the pile's top"},
     &PileSpec::drop_clearance},
}};

/// The optional bin (mm); defaults: BinWalls' initialisers.
inline constexpr std::array<ParamRow<BinWalls>, 2> kBinParams{{
    {{"half_width", "--bin-half-width", "bin half width", "mm", 1.0, 1e5, false, "the bin's inner half size in x and y"},
     &BinWalls::half_width},
    {{"height", "--bin-height", "bin height", "mm", 0.0, 1e5, false, "the bin's walls above the ground"}, &BinWalls::height},
}};

}  // namespace pinch::core
