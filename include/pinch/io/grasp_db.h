// The grasp database: an HDF5 file with a documented, versioned layout (ACRONYM-style grasps/transforms N x 4 x 4).
#pragma once
#include <string>

#include "pinch/core/grasp_set.h"

namespace pinch::io {

/// Layout version 1 (all lengths mm, angles rad):
///   /                      attrs format="pinch-grasp-db", version=1, conventions, generator
///   /inputs                attrs part_file, part_sha256, part_units, skeleton, gripper, params (the JSON used);
///                          datasets centre_of_mass[3], max_radius[1]
///   /grid                  attrs delta_d, delta_theta, delta_phi, average_radius, n_theta, n_phi; dataset n_d[S]
///   /grasps/transforms     N x 4 x 4 float64, T_part_gripper
///   /grasps/index          N x 4 int32 (segment, i_d, i_theta, i_phi)
///   /grasps/params         N x 3 float64 (d, theta, phi)
///   /grasps/status         N uint8 (0 contacts, 1 collision, 2 too_wide, 3 empty, 4 one_sided); attr names
///   /grasps/contact_range  N x 2 uint32 (first, count) into /contacts
///   /contacts/points       M x 3 float64, part frame;  /contacts/normals M x 3 (unit, into the part)
///   /contacts/finger       M uint8 (1 at -p, 2 at +p)
///   /grasps/quality        (once scored) attrs convention, method, mu, cone_edges, torque_scale, alpha; rho[3];
///                          q, r, Q N float64; reason N uint8 (grasp::QualityReason); flags N uint8 (1 stable,
///                          2 robust, 4 sigma_zero)
/// Written without timestamps, so equal inputs give byte-identical files; written to a temporary file, then renamed.
void write_grasp_db(const std::string& path, const core::GraspSet& set);

/// Reads and validates a version-1 database; throws InputError(path, dataset, why) for anything malformed.
core::GraspSet read_grasp_db(const std::string& path);

}  // namespace pinch::io
