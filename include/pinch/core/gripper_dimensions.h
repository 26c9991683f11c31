// The box gripper's dimensions as a table: key, label and limits, read by the gripper file and the studio's widgets.
#pragma once
#include <array>

#include "pinch/core/gripper.h"

namespace pinch::core {

/// One dimension of GripperSpec (mm). Its default is the member's initialiser in gripper.h.
struct GripperDimension {
  const char* key;    ///< JSON field of pinch-gripper
  const char* label;  ///< studio widget label
  double GripperSpec::*field;
  double lo, hi;      ///< inclusive limits, mm
};

inline constexpr std::array<GripperDimension, 9> kGripperDimensions{{
    {"max_opening", "opening", &GripperSpec::max_opening, 0.1, 1e4},
    {"finger_length", "finger length", &GripperSpec::finger_length, 0.1, 1e4},
    {"finger_width", "finger width", &GripperSpec::finger_width, 0.1, 1e4},
    {"finger_thickness", "finger thickness", &GripperSpec::finger_thickness, 0.1, 1e4},
    {"pad_length", "pad length", &GripperSpec::pad_length, 0.1, 1e4},
    {"insertion_depth", "insertion depth", &GripperSpec::insertion_depth, 0.0, 1e4},
    {"palm_width", "palm width", &GripperSpec::palm_width, 0.1, 1e4},
    {"palm_depth", "palm depth", &GripperSpec::palm_depth, 0.1, 1e4},
    {"palm_height", "palm height", &GripperSpec::palm_height, 0.1, 1e4},
}};

}  // namespace pinch::core
