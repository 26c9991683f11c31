// The small hand-edited JSON files: skeleton S_p, gripper spec and generation parameters.
#pragma once
#include <string>

#include "pinch/core/gripper.h"
#include "pinch/core/params.h"
#include "pinch/core/skeleton.h"

namespace pinch::core {
struct GraspSet;
}

namespace pinch::io {

/// Each reader checks types, ranges, finiteness and unknown fields, and throws InputError(file, field, why).
core::Skeleton read_skeleton(const std::string& path);
core::Params read_params(const std::string& path);

/// The same from text already in memory (for databases and sessions); `file` is only used in messages.
core::Skeleton parse_skeleton(const std::string& text, const std::string& file);
core::Params parse_params(const std::string& text, const std::string& file);

std::string skeleton_to_json(const core::Skeleton& s);
std::string gripper_to_json(const core::GripperSpec& g);
std::string params_to_json(const core::Params& p);
/// Records in a generated set the inputs that made it, as JSON: the part's units, the skeleton, the gripper file and
/// the parameters as the grid used them (R, Δθ and Δφ from set.grid, the pad radius from set.pad_radius). Every
/// caller of grasp::generate_grasps whose set is written or shown calls it; write_grasp_db refuses a set without.
void record_inputs(core::GraspSet& set, const char* part_units, const core::Skeleton& skeleton, const core::GripperSpec& gripper,
                   const core::Params& params);

/// Atomic writers.
void write_skeleton(const std::string& path, const core::Skeleton& s);

}  // namespace pinch::io
