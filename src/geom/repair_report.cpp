// The repair report in words and as JSON (no CGAL here: the grasp database and the CLI print it).
#include <cstdio>

#include "pinch/geom/mesh_repair.h"

namespace pinch::geom {

std::vector<std::string> RepairReport::lines() const {
  std::vector<std::string> out;
  auto add = [&](int n, const char* what) {
    if (n > 0) out.push_back(std::to_string(n) + " " + what);
  };
  add(degenerate_faces, "degenerate faces dropped");
  add(duplicate_faces, "duplicate faces dropped (either winding)");
  add(reoriented_faces, "faces reoriented to agree with their neighbours");
  add(split_vertices, "non-manifold vertices split");
  add(stitched_edges, "border edge pairs stitched");
  add(t_junctions, "T-junctions closed (a border vertex on another face's edge: the edge split there and stitched)");
  if (holes_filled > 0) out.push_back(std::to_string(holes_filled) + " holes filled with " + std::to_string(fill_faces) + " faces");
  if (openings_capped > 0)
    out.push_back(std::to_string(openings_capped) + " flat openings across " + std::to_string(capped_cycles) +
                  " boundary cycles closed with " + std::to_string(cap_faces) + " faces, the inner cycles kept open");
  add(holes_left, "holes too large to fill, left open");
  if (stray_pieces > 0)
    out.push_back(std::to_string(stray_pieces) + " stray pieces enclosing almost no volume dropped (" +
                  std::to_string(stray_faces) + " faces)");
  add(united_shells, "shells united with the shells they cross or lie in (their common volume counted once)");
  add(crossing_shells_left, "shells whose boxes overlap could not be united (a shell crosses itself, or the union "
                            "would not be a manifold surface): any volume they share counts twice");
  add(fill_self_intersections, "face pairs where the fills cross the surface");
  add(self_intersections, "pairs of self-intersecting faces (reported, not changed)");
  if (wrapped) {
    char buf[200];
    std::snprintf(buf, sizeof buf, "still open or broken: alpha-wrapped (alpha %.3g mm, offset %.3g mm, %d triangles, "
                  "%.3g mm from the surface) for the inside test, mass properties, suggestion and pile", wrap_alpha,
                  wrap_offset, wrap_triangles, wrap_distance);
    out.push_back(buf);
  }
  return out;
}

std::string RepairReport::to_json() const {
  char buf[1200];
  std::snprintf(buf, sizeof buf,
                "{\"enabled\": %s, \"merged_vertices\": %d, \"degenerate_faces\": %d, \"duplicate_faces\": %d, "
                "\"reoriented_faces\": %d, \"split_vertices\": %d, \"stitched_edges\": %d, \"t_junctions\": %d, \"holes_filled\": %d, "
                "\"fill_faces\": %d, \"openings_capped\": %d, \"capped_cycles\": %d, \"cap_faces\": %d, \"fill_self_intersections\": %d, \"holes_left\": %d, \"largest_hole_left_mm\": %.17g, \"stray_pieces\": %d, \"stray_faces\": %d, \"united_shells\": %d, \"crossing_shells_left\": %d, \"self_intersections\": %d, \"wrapped\": %s, "
                "\"wrap_alpha_mm\": %.17g, \"wrap_offset_mm\": %.17g, \"wrap_distance_mm\": %.17g, \"wrap_triangles\": %d}",
                enabled ? "true" : "false", merged_vertices, degenerate_faces, duplicate_faces, reoriented_faces,
                split_vertices, stitched_edges, t_junctions, holes_filled, fill_faces, openings_capped, capped_cycles, cap_faces, fill_self_intersections, holes_left, largest_hole_left, stray_pieces, stray_faces, united_shells, crossing_shells_left, self_intersections,
                wrapped ? "true" : "false", wrap_alpha, wrap_offset, wrap_distance, wrap_triangles);
  return buf;
}

bool RepairReport::changed() const {
  return degenerate_faces || duplicate_faces || reoriented_faces || split_vertices || stitched_edges || t_junctions ||
         holes_filled || openings_capped || stray_pieces || united_shells || wrapped;
}

}  // namespace pinch::geom
