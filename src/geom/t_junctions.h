// T-junctions closed: a border vertex on another face's border edge (faces tessellated apart), that edge split there and stitched.
#pragma once

#include "surface_mesh.h"

namespace pinch::geom::cgal {

// Where a border vertex lies within `tolerance` mm of a border edge it is not on (an exporter that tessellates
// each face on its own, a face cut finer than its neighbour), CGAL's border snapping splits the edge at the
// vertex and the stitch joins the halves. Kept only when it leaves fewer border edges than before; returns the
// vertices snapped so (0: the mesh is as it was).
int close_t_junctions(SurfaceMesh& sm, double tolerance);

}  // namespace pinch::geom::cgal
