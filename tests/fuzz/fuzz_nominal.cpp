// libFuzzer target: nominal grasps JSON through the strict reader.
#include "pinch/io/nominal_file.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = pinch::fuzz::as_file(data, size, ".json");
  return pinch::fuzz::accept_or_refuse([&] { pinch::io::read_nominal_grasps(path); });
}
