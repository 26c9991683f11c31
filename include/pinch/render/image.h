// RGBA8 images, PNG files (stb) and the comparison used by the screenshot tests.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace pinch::render {

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  ///< row-major, top row first
  const std::uint8_t* at(int x, int y) const { return &rgba[(static_cast<std::size_t>(y) * width + x) * 4]; }
};

/// Written to a temporary file, then renamed. Throws InputError naming the path.
void write_png(const std::string& path, const Image& image);
/// Throws InputError naming the path if it is missing or not a PNG.
Image read_png(const std::string& path);

struct ImageDiff {
  bool same_size = false;
  double differing_fraction = 1.0;  ///< pixels with any channel differing by more than the tolerance
  double psnr_db = 0.0;             ///< over RGB; infinity when identical
  int max_channel_difference = 255;
  Image difference;                 ///< |a - b| per channel, scaled ×4 for visibility
};
ImageDiff compare_images(const Image& actual, const Image& expected, int channel_tolerance);

}  // namespace pinch::render
