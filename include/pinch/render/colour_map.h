// A perceptual colour map for quality values, and the colours Pinch uses for everything else.
#pragma once
#include <Eigen/Core>

namespace pinch::render {

/// t in [0, 1] to linear-free sRGB in [0, 1]: a ramp in OKLab from deep blue-violet (L 0.35) through teal to
/// yellow (L 0.93), lightness linear in t so equal steps in quality look like equal steps. NaN maps to grey.
Eigen::Vector3f quality_colour(double t);

}  // namespace pinch::render
