// libFuzzer target: depth camera JSON through the strict reader and the camera's checks.
#include "pinch/sensing/depth_camera.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = pinch::fuzz::as_file(data, size, ".json");
  return pinch::fuzz::accept_or_refuse([&] {
    const auto camera = pinch::sensing::read_camera(path);
    pinch::sensing::check_camera(camera, {true, 150.0, 100.0}, path);
  });
}
