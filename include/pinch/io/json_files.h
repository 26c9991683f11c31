// The small hand-edited JSON files: skeleton S_p, gripper spec and generation parameters.
#pragma once
#include <string>

#include "pinch/core/gripper.h"
#include "pinch/core/params.h"
#include "pinch/core/skeleton.h"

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

/// Atomic writers.
void write_skeleton(const std::string& path, const core::Skeleton& s);

}  // namespace pinch::io
