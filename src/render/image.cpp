// PNG reading and writing through Debian's libstb, and image comparison with PSNR.
#include "pinch/render/image.h"

#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "pinch/core/error.h"
#include "pinch/core/atomic_file.h"

namespace pinch::render {

void write_png(const std::string& path, const Image& image) {
  std::string bytes;
  stbi_write_png_to_func([](void* ctx, void* data, int size) { static_cast<std::string*>(ctx)->append(static_cast<char*>(data), size); },
                         &bytes, image.width, image.height, 4, image.rgba.data(), image.width * 4);
  if (bytes.empty()) throw core::InputError(path, "image", "PNG encoding failed");
  core::write_file_atomically(path, bytes);
}

Image read_png(const std::string& path) {
  int w = 0, h = 0, n = 0;
  unsigned char* data = stbi_load(path.c_str(), &w, &h, &n, 4);
  if (!data) throw core::InputError(path, "image", std::string("not a readable PNG (") + stbi_failure_reason() + ")");
  Image img{w, h, std::vector<std::uint8_t>(data, data + static_cast<std::size_t>(w) * h * 4)};
  stbi_image_free(data);
  return img;
}

ImageDiff compare_images(const Image& a, const Image& b, int tol) {
  ImageDiff d;
  d.same_size = a.width == b.width && a.height == b.height;
  if (!d.same_size) return d;
  d.difference = Image{a.width, a.height, std::vector<std::uint8_t>(a.rgba.size(), 255)};
  std::size_t differing = 0;
  double sq = 0.0;
  d.max_channel_difference = 0;
  for (std::size_t p = 0; p < a.rgba.size() / 4; ++p) {
    bool differs = false;
    for (int c = 0; c < 3; ++c) {
      const int diff = std::abs(int(a.rgba[p * 4 + c]) - int(b.rgba[p * 4 + c]));
      d.max_channel_difference = std::max(d.max_channel_difference, diff);
      differs |= diff > tol;
      sq += double(diff) * diff;
      d.difference.rgba[p * 4 + c] = static_cast<std::uint8_t>(std::min(255, diff * 4));
    }
    differing += differs;
  }
  d.differing_fraction = double(differing) / double(a.rgba.size() / 4);
  const double mse = sq / double(a.rgba.size() / 4 * 3);
  d.psnr_db = mse == 0.0 ? std::numeric_limits<double>::infinity() : 10.0 * std::log10(255.0 * 255.0 / mse);
  return d;
}

}  // namespace pinch::render
