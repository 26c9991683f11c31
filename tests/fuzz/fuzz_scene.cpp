// libFuzzer target: scene JSON (pinch-scene) through the strict reader.
#include "pinch/render/scene.h"
#include "pinch/scene/scene_file.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = pinch::fuzz::as_file(data, size, ".json");
  return pinch::fuzz::accept_or_refuse([&] { pinch::scene::read_scene(path); });
}
