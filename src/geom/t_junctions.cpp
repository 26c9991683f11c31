// T-junctions closed with CGAL's border snapping (experimental in CGAL 5.5, shipped and tested there) and stitching.
#include "t_junctions.h"

#include <CGAL/Polygon_mesh_processing/internal/Snapping/snap.h>
#include <CGAL/Polygon_mesh_processing/stitch_borders.h>

namespace pinch::geom::cgal {

namespace {
namespace PMP = CGAL::Polygon_mesh_processing;

std::size_t border_edges(const SurfaceMesh& sm) {
  std::size_t n = 0;
  for (auto h : sm.halfedges()) n += sm.is_border(h);
  return n;
}
}  // namespace

int close_t_junctions(SurfaceMesh& sm, double tolerance) {
  const std::size_t before = border_edges(sm);
  if (before == 0) return 0;
  // tried on a copy: a mesh whose openings are true holes keeps its bytes
  SurfaceMesh trial = sm;
  auto [within, added] = trial.add_property_map<SurfaceMesh::Vertex_index, double>("v:pinch_snap_tolerance", tolerance);
  const std::size_t snapped = PMP::experimental::snap_borders(trial, within);
  trial.remove_property_map(within);
  if (snapped == 0) return 0;
  PMP::stitch_borders(trial);
  if (border_edges(trial) >= before) return 0;
  trial.collect_garbage();
  sm = std::move(trial);
  return static_cast<int>(snapped);
}

}  // namespace pinch::geom::cgal
