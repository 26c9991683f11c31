// libFuzzer target: grasp databases (HDF5 behind a SHA-256 line) through the validating reader.
#include "pinch/io/grasp_db.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = pinch::fuzz::as_file(data, size, ".h5");
  return pinch::fuzz::accept_or_refuse([&] { pinch::io::read_grasp_db(path); });
}
