// The stray pieces of a surface: closed specks beside the part that the repair drops, and the check that keeps those that cross it.
#pragma once

#include <cstddef>
#include <vector>

#include "surface_mesh.h"

namespace pinch::geom::cgal {

// The connected pieces that are stray (kStrayVolumeShare): closed, beside a closed piece that encloses volume,
// enclosing at most that share of the largest one's, and touching no other piece (a fin or a tetrahedron pinched
// onto the part at a split vertex is part of it). A pillow's two faces cancel exactly.
struct StrayPieces {
  std::vector<std::size_t> pieces;
  int faces = 0;
};

// the stray pieces, dropped from the mesh when `drop` (the piece map is a property of the mesh, hence not const)
StrayPieces stray_pieces(SurfaceMesh& sm, bool drop);

}  // namespace pinch::geom::cgal
