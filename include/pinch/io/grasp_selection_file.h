// The top-μ grasp set used online: a small JSON file that `pinch evaluate` and the studio read.
#pragma once
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "pinch/core/grasp_selection.h"
#include "pinch/core/grasp_set.h"

namespace pinch::io {

using core::GraspSelection;
using core::SelectedGrasp;

/// The samples `chosen` (best first) of a scored set, with q, r, Q, λ and every further measure; `database` (may be
/// empty: a set made in memory) and its SHA-256 say where they came from, `rule` how they were chosen.
GraspSelection make_selection(const core::GraspSet& set, const std::vector<std::size_t>& chosen, const std::string& database,
                              const std::string& rule);

/// {"format":"pinch-grasp-set","version":1,...}; transforms are 16 numbers, row-major T_part_gripper.
void write_grasp_selection(const std::string& path, const GraspSelection& s);
/// Strict reader; throws InputError(path, field, why).
GraspSelection read_grasp_selection(const std::string& path);

}  // namespace pinch::io
