// libFuzzer target: gripper JSON of either version through the one reader (relative paths anchored nowhere).
#include "pinch/describe/gripper_file.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return pinch::fuzz::accept_or_refuse([&] { pinch::describe::parse_gripper_file(std::string(reinterpret_cast<const char*>(data), size), "fuzz.json", "/nonexistent"); });
}
