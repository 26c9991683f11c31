// Contacts of one grasp: the cross-section in Psi_g, its extrema along p, and the ε bands at each finger (Fig. 5).
#pragma once
#include <vector>

#include "pinch/core/gripper.h"
#include "pinch/core/grasp.h"
#include "pinch/geom/cross_section.h"
#include "pinch/geom/triangle_index.h"

namespace pinch::grasp {

/// From the unclipped section (gripper-plane coordinates: x along p, z along a) of the part at `pose`:
/// - the section is clipped to the pad band z in [z_min, z_max]; reaching past a finger's inner face there is kTooWide;
/// - then to Psi_g; nothing left is kEmpty;
/// - finger 1 takes the clipped section within x <= x_min + ε, finger 2 within x >= x_max - ε;
/// - a band point is a contact only where the surface faces its finger (inward normal · p > 0 for finger 1, < 0
///   for finger 2); a finger left with none makes kOneSided;
/// - contacts are the end points of the band pieces, each with its triangle's inward normal. Points with equal
///   normals are reduced to the corners of their convex hull: the wrenches of one normal are affine in the point,
///   so the L1 wrench hull, and so q, is unchanged by the reduction.
/// Contacts are appended to `out` in the part frame.
core::GraspStatus find_contacts(const std::vector<geom::SectionSegment>& section, const core::Mesh& mesh,
                                const Eigen::Isometry3d& pose, const core::GraspRegion& region, double epsilon,
                                std::vector<core::Contact>& out);

/// The contacts of the gripper at `pose` (T_part_gripper) on its own: the part sliced in the gripper plane near the
/// grasp point, then find_contacts. `section` is the caller's scratch space; `out` is cleared first. What a single
/// grasp, the Monte Carlo's draws and the pile's loads compute (the dense sampler shares one slice list per position).
/// `triangles` indexes the part's mesh: a caller with many poses builds it once.
core::GraspStatus contacts_at(const geom::TriangleIndex& triangles, const core::GripperSpec& gripper, const Eigen::Isometry3d& pose,
                              double epsilon, std::vector<geom::SectionSegment>& section, std::vector<core::Contact>& out);

}  // namespace pinch::grasp
