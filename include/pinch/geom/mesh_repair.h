// Repair on import: CGAL's polygon-soup repair, orientation, border stitching and hole filling, the count of
// self-intersections, and an alpha-wrapped watertight stand-in for meshes that stay open or broken.
#pragma once
#include <string>
#include <vector>

#include "pinch/core/mesh.h"

namespace pinch::geom {

struct RepairOptions {
  bool repair = true;  ///< false (--no-repair): the file's triangles as they are, only welded and counted
  /// A hole is filled when its boundary has at most this many edges and its bounding box's diagonal is at most
  /// `max_hole_fraction` of the part's: pinholes, cracks, a cap a scan left open;
  /// not a missing side, which the wrap then closes.
  int max_hole_edges = 1000;
  double max_hole_fraction = 0.5;
  /// Alpha wrapping of a mesh that stays open or non-manifold, in mm. 0 chooses alpha = the larger of diagonal /
  /// kWrapAlphaDivisor and kWrapHoleFactor times the largest hole left open (a smaller ball would enter the part
  /// through the hole and wrap the sheet on both sides, a skin instead of a solid), at most the diagonal; and
  /// offset = alpha / kWrapOffsetDivisor.
  double wrap_alpha = 0.0;
  double wrap_offset = 0.0;
  /// false: the surface's self-intersections are not counted (RepairReport::self_intersections stays -1), for
  /// the verbs that read a part another file recorded and write no repair record: the count is a scan's slowest
  /// step of loading (CGAL's box intersection), and nothing but the report and the suggestion reads it
  bool count_self_intersections = true;
};
constexpr double kWrapAlphaDivisor = 40.0;  ///< alpha as a share of the bounding-box diagonal
constexpr double kWrapHoleFactor = 1.5;     ///< alpha at least this many times the largest open hole
constexpr double kWrapOffsetDivisor = 30.0;  ///< offset as a share of alpha (CGAL's own default ratio)
/// A closed piece of the surface whose enclosed volume is at most this share of the largest piece's is a stray
/// piece: a scan's floating speck, or a stray triangle the hole filling closed into a flat pillow.
constexpr double kStrayVolumeShare = 1e-3;
/// A border vertex this share of the diagonal or nearer to a border edge lies on it (a T-junction): a few float
/// roundings of a point computed on the edge of a part about the origin. Wider tolerances let CGAL's vertex-vertex
/// snapping move nearby corners as well, which opens gaps the hole filling then has to close.
constexpr double kTJunctionTolerance = 1e-7;

/// Every change the repair made, and what it found; zero means nothing of that kind.
struct RepairReport {
  bool enabled = true;
  int merged_vertices = 0;      ///< vertices joined (the weld at 1e-7 of the diagonal, then CGAL's exact merge)
  int degenerate_faces = 0;     ///< faces with two equal corners, dropped
  int duplicate_faces = 0;      ///< faces repeating another, in either winding, dropped
  int reoriented_faces = 0;     ///< faces whose winding was reversed to agree with their neighbours
  int split_vertices = 0;       ///< non-manifold vertices duplicated so that each fan is its own vertex
  int stitched_edges = 0;       ///< pairs of coincident border edges joined
  int t_junctions = 0;          ///< border vertices on another border edge (kTJunctionTolerance): the edge split there, stitched
  int holes_filled = 0;         ///< boundary cycles closed by triangulation
  int fill_faces = 0;           ///< faces added to fill them
  /// flat openings closed whole: a large open cycle and the cycles in its plane within it (a lost face around its
  /// bores), the region between them triangulated, the bores left open
  int openings_capped = 0;
  int capped_cycles = 0;        ///< the boundary cycles they had
  int cap_faces = 0;            ///< faces added to close them
  /// face pairs the fills made cross: a cut face's outline and its bores, each filled on its own, overlap. The
  /// solid is still right for the inside test (the overlaps cancel), but the suggested skeleton may suffer.
  int fill_self_intersections = 0;
  int holes_left = 0;           ///< boundary cycles too large to fill
  int stray_pieces = 0;         ///< closed pieces beside the part enclosing almost no volume, dropped (kStrayVolumeShare)
  int stray_faces = 0;          ///< the faces they had
  double largest_hole_left = 0.0;  ///< mm: bounding-box diagonal of the largest of them
  int united_shells = 0;        ///< shells merged into the shells they cross or lie in (geom::unite_crossing_shells)
  /// shells in groups that could not be united: a shell crosses itself, or the union would not be a manifold
  /// surface (shells that share an edge: a pinched edge split in two, boxes built edge to edge)
  int crossing_shells_left = 0;
  int self_intersections = 0;   ///< pairs of faces that intersect other than at a shared edge or vertex; -1: not counted
  bool wrapped = false;         ///< the mesh stayed open or broken: the solid is CGAL's alpha wrap of it
  double wrap_alpha = 0.0, wrap_offset = 0.0;  ///< mm
  double wrap_distance = 0.0;   ///< mm: largest vertex distance between the wrap and the surface, both ways
  int wrap_triangles = 0;
  /// One line per kind of repair made, e.g. "1294 duplicate faces dropped"; empty when nothing was changed (merged
  /// vertices are not listed: see changed()).
  std::vector<std::string> lines() const;
  /// True when a face was dropped, turned or added, or the solid is a wrap. Merging vertices is not a change: an
  /// STL stores every corner of every face, and welding them is how any mesh is read.
  bool changed() const;
  /// A flat JSON object of every field above (recorded in grasp databases and printed by pinch info --json).
  std::string to_json() const;
};

struct RepairResult {
  core::Mesh surface;  ///< the repaired surface: where contacts are taken
  core::Mesh solid;    ///< the closed stand-in when `report.wrapped`, else empty (the surface is the solid)
  RepairReport report;
};

/// The faces that cross another face other than at a shared edge or vertex (CGAL's self_intersections), sorted,
/// each once. Throws std::invalid_argument unless every face fits a manifold surface (as a marching mesh does).
std::vector<int> self_intersecting_faces(const core::Mesh& mesh);

/// What keeps `mesh` from being a surface that CGAL's remeshing and mean-curvature flow can take: "" when it is
/// one (every face fits a manifold surface, it is closed, no face has zero area, no piece is stray, at most
/// `benign_crossings` pairs of faces cross), else the first defect found, e.g. "12 pairs of faces cross". Zero-area
/// faces are what isotropic remeshing's relaxation divides by; a flat pillow is what it crashes on; crossing shells
/// fold the flow onto itself. The crossings a hole
/// fill made (RepairReport::fill_self_intersections) are benign: coplanar overlaps whose sides cancel.
/// `known_crossings` >= 0 is the mesh's crossing count when the repair has already counted it (the costly test).
std::string remeshing_defect(const core::Mesh& mesh, int benign_crossings = 0, int known_crossings = -1);

/// CGAL's alpha wrap of any triangle soup (mm): closed, 2-manifold, wound outwards, with no zero-area face.
/// `alpha` and `offset` as in RepairOptions, both > 0.
core::Mesh alpha_wrap(const core::Mesh& soup, double alpha, double offset);

/// Repairs a welded mesh (mm, part frame). The surface's vertex and face order are kept when nothing is
/// changed. Deterministic. Never throws for a mesh with at least one face.
RepairResult repair_mesh(const core::Mesh& welded, const RepairOptions& options);

}  // namespace pinch::geom
