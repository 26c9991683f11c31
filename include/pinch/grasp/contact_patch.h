// The pads' contact patches: where each pad of a closed parallel-jaw grasp presses the part, found on a grid.
#pragma once
#include <array>
#include <vector>

#include "pinch/core/grasp.h"
#include "pinch/core/grasp_set.h"
#include "pinch/core/gripper.h"
#include "pinch/core/mesh.h"
#include "pinch/core/params.h"
#include "pinch/geom/part.h"
#include "pinch/geom/triangle_index.h"

namespace pinch::grasp {

/// Cells along each side of the grid a pad's patch is found on: the smallest patch the model resolves is one cell.
inline constexpr int kPatchCells = 12;

/// The patch of a uniformly pressed disc of radius a: torsion radius (2/3)a, tilt radius a, area πa².
core::PadPatch disc_patch(double a);

/// Radius of the smallest ball about the grasp point that holds both pads' faces over Psi_g's band and the fingers'
/// width: the triangles farther away cannot touch a pad.
double pad_reach(const core::GripperSpec& gripper);

/// Both pads' patches (finger 1 at -x, finger 2 at +x) of the gripper at `pose` (T_part_gripper) closed on the part
/// to `gap` (mm; where a linkage hand's pads have moved along z). Each pad's face is a kPatchCells² grid over the
/// fingers' width (y) and Psi_g's band (z). Per cell, the part's surface nearest that pad along x is where the pad
/// meets it as it closes; the patch is the cells whose surface lies within `epsilon` of the first the pad meets
/// (the soft-finger tolerance of the contacts, so that a pad on a curved face presses a band, not a line). Which way
/// a face is wound does not matter: a double-sided export gives the same patch. A pad that meets no cell centre (a
/// feature thinner than a cell) presses one cell. Only the triangles in `near` are looked at.
std::array<core::PadPatch, 2> pad_patches(const core::Mesh& mesh, const std::vector<int>& near, const Eigen::Isometry3d& pose,
                                          const core::GripperSpec& gripper, double gap, double epsilon);

/// The triangles of `near` as pad_patches reads them, from the mesh, which must outlive them. lambda_patch makes them
/// once per skeleton position, for all its orientations. From a cluster query, the clusters too: a pad then looks
/// only at the clusters whose balls reach its face (on a scan, a few of the hundreds of thousands near the point).
struct PatchCandidates {
  const core::Mesh* mesh = nullptr;
  geom::TriangleIndex::Near clusters;  ///< the triangles; their clusters' balls when they came from a cluster query
};
PatchCandidates patch_candidates(const core::Mesh& mesh, const std::vector<int>& near);
PatchCandidates patch_candidates(const core::Mesh& mesh, geom::TriangleIndex::Near near);
std::array<core::PadPatch, 2> pad_patches(const PatchCandidates& candidates, const Eigen::Isometry3d& pose,
                                          const core::GripperSpec& gripper, double gap, double epsilon);

/// The registry's lambda_patch (measures.h): for the robust samples of a scored set (others get 0), λ straight down
/// with each pad pressing its own patch, found where the grasp's contacts are. λ itself keeps the pad-sized disc, as
/// both engines' pads have it where they touch at a point. Robust samples only, as p_hold: the patches cost more than
/// the rest of λ, and a planner's sets are drawn from the robust ones.
/// Skeleton positions run on `threads` (0: all cores); the column is the same for any count.
std::vector<double> lambda_patch(const geom::Part& part, const core::GripperSpec& gripper, const core::Params& params,
                                 const core::GraspSet& set, int threads = 0);

/// The contacts' extent along the pinching axis (the pose's x), mm: how far the pads have closed.
double contact_gap(const core::Contact* contacts, std::size_t count, const Eigen::Isometry3d& pose);

}  // namespace pinch::grasp
