// Floor-referenced depth scale and edge-preserving smoothing of a depth frame.
#include "pinch/sensing/depth_filter.h"

#include <algorithm>
#include <cmath>

namespace pinch::sensing {

DepthConditioning conditioning_for(NoiseModel model) {
  switch (model) {
    case NoiseModel::kNone:
    case NoiseModel::kDropout: return {};
    case NoiseModel::kNguyen: return {false, 2, 6.0, 4.0};
    case NoiseModel::kDexNet: return {true, 6, 15.0, 8.0};
  }
  return {};
}

namespace {

// seen / expected depth of the ground plane z = 0, over the pixels whose ray meets it; the median is the frame's
// scale when most of the image is floor
double floor_scale(const DepthFrame& f, const DepthCamera& c) {
  std::vector<double> ratios;
  const Eigen::Vector3d eye = c.world_T_camera.translation();
  for (int v = 0; v < f.height; v += 2)
    for (int u = 0; u < f.width; u += 2) {
      const float z = f.at(u, v);
      if (z <= 0) continue;
      const Eigen::Vector3d ray = c.back_project(u, v, 1.0) - eye;  // the point at depth 1 along the pixel's ray
      if (ray.z() >= 0) continue;
      ratios.push_back(z / (-eye.z() / ray.z()));
    }
  if (ratios.empty()) return 1.0;
  std::nth_element(ratios.begin(), ratios.begin() + ratios.size() / 2, ratios.end());
  return ratios[ratios.size() / 2];
}

void smooth(DepthFrame& f, int r, double range) {
  const DepthFrame in = f;
  for (int v = 0; v < f.height; ++v)
    for (int u = 0; u < f.width; ++u) {
      const float z = in.at(u, v);
      if (z <= 0) continue;
      double sum = 0;
      int n = 0;
      for (int y = std::max(0, v - r); y <= std::min(f.height - 1, v + r); ++y)
        for (int x = std::max(0, u - r); x <= std::min(f.width - 1, u + r); ++x)
          if (const float q = in.at(x, y); q > 0 && std::abs(q - z) <= range) sum += q, ++n;
      f.at(u, v) = static_cast<float>(sum / n);
    }
}

}  // namespace

double condition_depth(DepthFrame& frame, const DepthCamera& camera, const DepthConditioning& c) {
  double scale = 1.0;
  if (c.floor_scale) {
    scale = floor_scale(frame, camera);
    if (scale > 0)
      for (float& z : frame.depth_mm) z = static_cast<float>(z / scale);
  }
  if (c.smoothing_radius_px > 0) smooth(frame, c.smoothing_radius_px, c.smoothing_range_mm);
  return scale;
}

}  // namespace pinch::sensing
