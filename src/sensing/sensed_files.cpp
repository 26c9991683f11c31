// Writers of the depth PNG and the cloud PLY.
#include "pinch/sensing/sensed_files.h"

#include <algorithm>
#include <cstring>

#include "pinch/core/atomic_file.h"
#include "pinch/render/colour_map.h"
#include "pinch/render/image.h"

namespace pinch::sensing {

void write_depth_png(const std::string& path, const DepthFrame& f) {
  float lo = 1e30f, hi = 0.0f;
  for (float d : f.depth_mm)
    if (d > 0) lo = std::min(lo, d), hi = std::max(hi, d);
  render::Image img{f.width, f.height, std::vector<std::uint8_t>(static_cast<std::size_t>(f.width) * f.height * 4, 0)};
  for (std::size_t i = 0; i < f.depth_mm.size(); ++i) {
    std::uint8_t* px = &img.rgba[i * 4];
    px[3] = 255;
    if (f.depth_mm[i] <= 0) continue;
    const double t = hi > lo ? (hi - f.depth_mm[i]) / (hi - lo) : 1.0;
    const Eigen::Vector3f c = render::quality_colour(t);
    for (int k = 0; k < 3; ++k) px[k] = static_cast<std::uint8_t>(std::clamp(c[k], 0.0f, 1.0f) * 255.0f + 0.5f);
  }
  render::write_png(path, img);
}

void write_cloud_ply(const std::string& path, const std::vector<Eigen::Vector3d>& points) {
  std::string out = "ply\nformat binary_little_endian 1.0\ncomment pinch sensed cloud: world frame, z up, mm\nelement vertex " +
                    std::to_string(points.size()) + "\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
  const std::size_t head = out.size();
  out.resize(head + points.size() * 12);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const float xyz[3] = {float(points[i].x()), float(points[i].y()), float(points[i].z())};
    std::memcpy(&out[head + i * 12], xyz, 12);  // x86 and ARM Linux are little-endian
  }
  core::write_file_atomically(path, out);
}

}  // namespace pinch::sensing
