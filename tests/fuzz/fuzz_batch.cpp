// libFuzzer target: batch manifests through the strict reader.
#include "pinch/io/batch_manifest.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = pinch::fuzz::as_file(data, size, ".json");
  return pinch::fuzz::accept_or_refuse([&] { pinch::io::read_batch_manifest(path); });
}
