// The studio's sensed view's state: what the depth camera panel holds, and what a sensing job returns.
#pragma once
#include <vector>

#include "pinch/sensing/sensed_pile.h"

namespace pinch::studio {

/// The widgets' own state: the camera file, the noise model, what the pile view shows, the part inspected.
struct SensedPanel {
  enum class Show { kTruth, kEstimates, kCloud };
  char camera_path[512] = "assets/cameras/d435_overhead.json";
  int noise = 0;  ///< index into sensing::NoiseModel
  Show show = Show::kEstimates;
  int inspected = -1;  ///< true part, -1: none
};

struct SensedResult {
  sensing::SensedPile sensed;
  std::vector<Eigen::Vector3d> cloud;  ///< the conditioned frame's points, world frame
};

}  // namespace pinch::studio
