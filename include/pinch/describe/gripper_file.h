// The Pinch gripper file: version 1 is the box gripper's dimensions, version 2 names a maker's description and
// the choices Pinch needs (fingers, joints, pads, TCP); either becomes a core::GripperSpec.
#pragma once
#include <string>

#include "pinch/core/gripper.h"
#include "pinch/describe/gripper_model.h"

namespace pinch::describe {

/// Reads either version. Version 2's relative paths (description, packages) are relative to the file's folder; the
/// spec's recorded JSON (io::gripper_to_json) has them absolute, with what the model found under "derived" and the
/// description's SHA-256, so a database's gripper can be read again and is refused if the description changed.
core::GripperSpec read_gripper_file(const std::string& path, GripperModelFacts* facts = nullptr);

/// The same for text: `file` names it in errors, `base_dir` anchors relative paths.
core::GripperSpec parse_gripper_file(const std::string& text, const std::string& file, const std::string& base_dir,
                                     GripperModelFacts* facts = nullptr);

}  // namespace pinch::describe
