// libFuzzer target: the online grasp-set JSON (pinch select's output, symmetries and all) through the strict reader.
#include "pinch/io/grasp_selection_file.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = pinch::fuzz::as_file(data, size, ".json");
  return pinch::fuzz::accept_or_refuse([&] { pinch::io::read_grasp_selection(path); });
}
