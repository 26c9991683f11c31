// Depth noise models of real sensors, applied to an ideal depth frame with a deterministic seed.
#pragma once
#include <string>
#include <string_view>

#include "pinch/sensing/depth_frame.h"

namespace pinch::sensing {

/// kDexNet: Dex-Net 2.0's (Mahler et al. 2017): each image × a gamma factor of shape k (mean 1, variance 1/k), plus
/// Gaussian noise of σ on a grid of 1/rescale the resolution, bilinearly interpolated, on valid pixels.
/// kNguyen: Nguyen, Izadi and Lovell 2012's structured-light model: axial σ_z(z, θ) = 1.2 mm + 1.9 mm·(z/m − 0.4)²
/// + 0.1 mm/√(z/m) · θ²/(π/2 − θ)², lateral σ_L(θ) = 0.8 px + 0.035 px · θ/(π/2 − θ) (each pixel takes the depth of
/// a neighbour that far off), θ the angle between the surface normal and the ray.
/// kDropout: no depth where θ exceeds a grazing limit, or where the second viewpoint (projector or other imager,
/// the camera's baseline along its +x) cannot see the point: the shadow.
enum class NoiseModel { kNone, kDexNet, kNguyen, kDropout };

struct NoiseParams {
  double gamma_shape = 1000.0;   ///< Dex-Net: k of the multiplicative gamma factor
  double gp_sigma_mm = 5.0;      ///< Dex-Net: σ of the interpolated Gaussian noise (0.005 m)
  int gp_rescale = 4;            ///< Dex-Net: the noise grid is width/rescale × height/rescale
  double grazing_deg = 75.0;     ///< dropout: no return past this angle of incidence
  double shadow_tolerance_mm = 2.0;  ///< dropout: hidden from the second viewpoint by more than this
};

/// "none", "dexnet", "nguyen", "dropout"; and back (throws std::invalid_argument with the names allowed).
std::string_view name(NoiseModel model);
NoiseModel noise_model(const std::string& name);

/// Adds `model`'s noise to `frame` (seen by `camera`) in place; the same seed gives the same frame. kDropout needs
/// `second` (the ideal frame from camera.second_viewpoint()), the others ignore it.
void add_noise(DepthFrame& frame, const DepthCamera& camera, NoiseModel model, unsigned seed,
               const DepthFrame* second = nullptr, const NoiseParams& params = {});

}  // namespace pinch::sensing
