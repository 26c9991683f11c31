// Messy copies of a clean part, as real files come: doubled faces, holes, a cut-open shell, shuffled and flipped
// winding, unshared vertices, other units. The project's own test corpus for repair on import (no third-party files).
#pragma once
#include <string>
#include <vector>

#include "pinch/core/mesh.h"

namespace pinch::geom {

struct MessyVariant {
  std::string name;        ///< e.g. "doubled_faces"
  core::Mesh mesh;         ///< in the variant's own units
  std::string units;       ///< "mm", "in" or "m": what the numbers are in
  std::string what;        ///< one line: what was done to the clean mesh
};

/// Every variant of `clean` (closed, mm), deterministic for a seed:
/// doubled_faces (each face again, reversed), punched_holes (three small patches removed), cut_open (the shell cut
/// by a plane through the top 3 % of its height, the cap removed), shuffled_winding (faces in random order, a third
/// of them reversed), unshared_vertices (every face its own three vertices, as STL stores them, moved by up to 1e-9
/// of the size), inches and metres (scaled to those units).
std::vector<MessyVariant> messy_variants(const core::Mesh& clean, unsigned seed = 1);

/// Every triangle cut in four at its edges' midpoints, `levels` times, each its own three vertices: the same
/// surface, as densely as a fine scanner exports it (the scan-like con-rod twice over: 1.15 million triangles).
core::Mesh subdivided(core::Mesh mesh, int levels);

}  // namespace pinch::geom
