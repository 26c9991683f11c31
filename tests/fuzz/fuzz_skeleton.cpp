// libFuzzer target: skeleton JSON (pinch-skeleton) through the strict reader.
#include "pinch/io/json_files.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return pinch::fuzz::accept_or_refuse([&] { pinch::io::parse_skeleton(std::string(reinterpret_cast<const char*>(data), size), "fuzz.json"); });
}
