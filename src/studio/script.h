// pinch-studio --script: a file of commands run headless under OSMesa, one line each, over the studio's operations.
#pragma once
#include <string>

#include "pinch/core/gripper.h"

namespace pinch::studio {

/// Runs the script at `path` in a w x h headless studio; returns the exit status (0, or 2 at the first failing line,
/// reported with its number). The commands are listed in script.cpp's table and the README.
int run_script(const std::string& path, int w, int h, const core::GripperSpec& gripper);

}  // namespace pinch::studio
