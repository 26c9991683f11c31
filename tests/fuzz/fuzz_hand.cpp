// libFuzzer target: a version-2 Pinch gripper file through parse_gripper_file, its relative paths anchored in the
// bad-corpus folder tests/data/bad/hand/support (beside the small URDFs its seed good.json points at), so a mutated file builds
// real hands: description read, links posed, pads found.
#include "pinch/describe/gripper_file.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return pinch::fuzz::accept_or_refuse(
      [&] { pinch::describe::parse_gripper_file(std::string(reinterpret_cast<const char*>(data), size), "fuzz.json", PINCH_HAND_CORPUS); });
}
