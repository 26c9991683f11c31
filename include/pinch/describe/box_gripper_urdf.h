// The box gripper written as a maker would describe it: a URDF of its palm and two fingers, and the Pinch
// gripper file that reads it back as the same gripper (the test that a described hand is built right).
#pragma once
#include <string>

#include "pinch/core/gripper.h"

namespace pinch::describe {

/// URDF (metres, as URDF is): link "palm" in the box gripper's frame G; "finger_1", "finger_2" on prismatic joints
/// along -x and +x (the second mimics the first, q the half-opening), each with a "finger" and a "pad" box element.
std::string box_gripper_urdf(const core::GripperSpec& g);

/// A version-2 Pinch gripper file for that URDF at `urdf_path`, G's origin at the box gripper's (its TCP).
std::string box_gripper_file(const core::GripperSpec& g, const std::string& urdf_path);

}  // namespace pinch::describe
