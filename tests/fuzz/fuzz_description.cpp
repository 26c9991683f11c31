// libFuzzer target: a hand's description through read_gripper_description; the first byte picks URDF, xacro or SDF.
#include "pinch/describe/gripper_description.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  static const char* kExtensions[] = {".urdf", ".xacro", ".sdf"};
  const std::string path = pinch::fuzz::as_file(data + 1, size - 1, kExtensions[data[0] % 3]);
  return pinch::fuzz::accept_or_refuse([&] { pinch::describe::read_gripper_description(path, {}); });
}
