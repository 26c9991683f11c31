// The OKLab quality ramp (Ottosson's OKLab to linear sRGB, then the sRGB transfer curve).
#include "pinch/render/colour_map.h"

#include <algorithm>
#include <cmath>

namespace pinch::render {
namespace {
float encode_srgb(float c) {
  c = std::clamp(c, 0.0f, 1.0f);
  return c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}
}  // namespace

Eigen::Vector3f quality_colour(double t) {
  if (!std::isfinite(t)) return {0.6f, 0.6f, 0.6f};
  t = std::clamp(t, 0.0, 1.0);
  // lightness rises linearly; hue turns from 285° (violet) to 100° (yellow) the short way through teal and green
  const double L = 0.35 + 0.58 * t, C = 0.10 + 0.06 * t, h = (285.0 - 185.0 * t) * M_PI / 180.0;
  const double a = C * std::cos(h), b = C * std::sin(h);
  const double l_ = L + 0.3963377774 * a + 0.2158037573 * b, m_ = L - 0.1055613458 * a - 0.0638541728 * b,
               s_ = L - 0.0894841775 * a - 1.2914855480 * b;
  const double l = l_ * l_ * l_, m = m_ * m_ * m_, s = s_ * s_ * s_;
  return {encode_srgb(float(4.0767416621 * l - 3.3077115913 * m + 0.2309699292 * s)),
          encode_srgb(float(-1.2684380046 * l + 2.6097574011 * m - 0.3413193965 * s)),
          encode_srgb(float(-0.0041960863 * l - 0.7034186147 * m + 1.7076147010 * s))};
}

}  // namespace pinch::render
