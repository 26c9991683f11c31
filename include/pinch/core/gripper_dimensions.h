// The box gripper's dimensions as a parameter table (param_table.h): read by the gripper file and the studio.
#pragma once
#include <array>

#include "pinch/core/gripper.h"
#include "pinch/core/param_table.h"

namespace pinch::core {

/// One dimension of GripperSpec (mm). Its default is the member's initialiser in gripper.h.
using GripperDimension = ParamRow<GripperSpec>;

inline constexpr std::array<GripperDimension, 9> kGripperDimensions{{
    {{"max_opening", nullptr, "opening", "mm", 0.1, 1e4, false, "the gap between the inner finger faces, fully opened"}, &GripperSpec::max_opening},
    {{"finger_length", nullptr, "finger length", "mm", 0.1, 1e4, false, "each finger along z, from the palm face to the fingertip"}, &GripperSpec::finger_length},
    {{"finger_width", nullptr, "finger width", "mm", 0.1, 1e4, false, "each finger along y"}, &GripperSpec::finger_width},
    {{"finger_thickness", nullptr, "finger thickness", "mm", 0.1, 1e4, false, "each finger along x"}, &GripperSpec::finger_thickness},
    {{"pad_length", nullptr, "pad length", "mm", 0.1, 1e4, false, "the contact pads at the fingertips, along z: the height of Psi_g"}, &GripperSpec::pad_length},
    {{"insertion_depth", nullptr, "insertion depth", "mm", 0.0, 1e4, false, "the grasp point to the fingertip plane, along z"}, &GripperSpec::insertion_depth},
    {{"palm_width", nullptr, "palm width", "mm", 0.1, 1e4, false, "the palm along x"}, &GripperSpec::palm_width},
    {{"palm_depth", nullptr, "palm depth", "mm", 0.1, 1e4, false, "the palm along y"}, &GripperSpec::palm_depth},
    {{"palm_height", nullptr, "palm height", "mm", 0.1, 1e4, false, "the palm along z"}, &GripperSpec::palm_height},
}};

}  // namespace pinch::core
