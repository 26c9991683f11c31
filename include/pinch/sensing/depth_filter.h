// The cell's own conditioning of a noisy depth frame before pose estimation: its scale re-referenced to the bin's
// known floor, and an edge-preserving smoothing, each set for the sensor in use.
#pragma once
#include "pinch/sensing/depth_frame.h"
#include "pinch/sensing/depth_noise.h"

namespace pinch::sensing {

struct DepthConditioning {
  bool floor_scale = false;      ///< divide every depth by the median ratio of seen to expected floor depth
  int smoothing_radius_px = 0;   ///< 0: off; else the mean over (2r + 1)² pixels of those within the range below
  double smoothing_range_mm = 0; ///< neighbours further than this from the centre's depth are another surface
  double floor_margin_mm = 3.0;  ///< what the estimation takes as the floor's (EstimationParams::floor_margin_mm)
};

/// What a cell sets for each noise model: nothing for ideal frames and dropout (which only removes pixels); for
/// Nguyen's a 5 × 5 smoothing within 6 mm; for Dex-Net's, whose gamma factor scales the whole frame and whose
/// interpolated noise has σ = 5 mm on a 4-pixel grid, the floor scale and a 13 × 13 smoothing within 15 mm.
DepthConditioning conditioning_for(NoiseModel model);

/// Conditions `frame` in place; returns the floor scale applied (1: none).
double condition_depth(DepthFrame& frame, const DepthCamera& camera, const DepthConditioning& c);

}  // namespace pinch::sensing
