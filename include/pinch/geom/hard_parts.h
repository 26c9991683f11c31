// The mesh classes users bring that once crashed, hung or misled the pipeline, made by our own generators.
#pragma once
#include <string>
#include <vector>

#include "pinch/core/mesh.h"

namespace pinch::geom {

constexpr int kSpeckPatches = 30;    ///< conrod_scan_specks' small curved open patches (18 triangles each)
constexpr int kSpeckTriangles = 20;  ///< and its lone triangles

struct HardPart {
  std::string name;    ///< file stem, e.g. "conrod_pinched_edge"
  core::Mesh mesh;     ///< in the part's own units
  std::string units;   ///< "mm", "m" or "in": what the numbers are in
  std::string format;  ///< "stl" or "dae" (COLLADA, which declares its unit)
  std::string what;    ///< one line: what the part is and what is wrong with it
};

/// The hard classes, deterministic for a seed (the con-rod `conrod` is the clean CAD con-rod in mm):
/// conrod_pinched_edge (a fin on one edge: a non-manifold edge; two zero-area slivers closing split edges),
/// coupling_double_sided (the nut at 6x with a tetrahedron standing on one corner, a non-manifold vertex; every
/// face twice, each pair in random order and winding, as a double-sided export), cup_rolled_rim_metres,
/// hammer_inch (a claw hammer of nine interpenetrating box shells, in inches, COLLADA: open loops, shells that
/// share edges, a doubled shell), dome_sheet_metres (an open spherical cap 470 mm across, 140 mm tall, in metres),
/// conrod_scan_specks (the con-rod among kSpeckPatches + kSpeckTriangles floating specks and one back-to-back
/// triangle, mm), gear_many_teeth (a 32 mm spur gear with 48 teeth, finely meshed, mm).
std::vector<HardPart> hard_parts(const core::Mesh& conrod, const core::Mesh& hex_nut, unsigned seed = 1);

/// Writes `h` into `dir` as DIR/NAME.FORMAT (STL, or COLLADA with its unit declared) and returns the path.
std::string write_hard_part(const HardPart& h, const std::string& dir);

}  // namespace pinch::geom
