// A simulated pick as a sequence of PNG images (pinch pick --frames): the pile as the pick moves it, the gripper's
// three solids, one camera for the whole sequence.
#pragma once
#include <string>
#include <vector>

#include "pinch/bin_picking/pick.h"
#include "pinch/geom/part.h"

namespace pinch::cli {

/// Writes DIR/PREFIX_000.png, ... one image per frame (w x h, headless), the picked part coloured as the first
/// option and the time, phase and, on the last, the outcome written in the corner. Returns the number written.
int write_pick_frames(const std::string& dir, const std::string& prefix, const geom::Part& part, const core::Pile& pile,
                      int picked, const core::GripperSpec& gripper, const bin_picking::PickResult& pick, int w, int h);

}  // namespace pinch::cli
