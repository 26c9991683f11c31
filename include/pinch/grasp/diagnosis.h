// Why a part yields no grasps, said in words: a fit check before sampling (can the gripper close on the part
// anywhere along the skeleton, and in which units it could) and the reason a set has no robust grasp.
#pragma once
#include <array>
#include <string>

#include "pinch/core/gripper.h"
#include "pinch/core/grasp_set.h"
#include "pinch/core/params.h"
#include "pinch/core/skeleton.h"
#include "pinch/geom/part.h"

namespace pinch::grasp {

struct FitCheck {
  bool fits = false;          ///< some checked pose has a section no wider than the opening in the pad band
  double narrowest = 0.0;     ///< mm: the narrowest section width found across the pinching direction
  int poses = 0;              ///< poses checked
  std::string advice;         ///< when it does not fit: which units would make it fit, or "" if none
};

/// Slices the part at up to kFitPositions positions along the skeleton, 8 pinching directions each (φ = 0), and
/// measures each section's width along p within the pads' band. Cheap: no collision, no contacts, no quality.
constexpr int kFitPositions = 200;
FitCheck check_fit(const geom::Part& part, const core::Skeleton& skeleton, const core::GripperSpec& gripper,
                   const core::Params& params);

/// "" when the set has a robust grasp; else one line saying why not, e.g. "0 robust: every segment has fewer than
/// 3 positions along d (delta_d 3 mm, the longest segment 4.2 mm)".
std::string explain_no_robust(const core::GraspSet& set, const std::array<int, 3>& rho);

}  // namespace pinch::grasp
