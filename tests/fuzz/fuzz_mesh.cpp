// libFuzzer target: part meshes (STL, OBJ, PLY, OFF by the first byte) through import, weld, repair and analysis.
#include "pinch/geom/part.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  static const char* const kExtensions[] = {".stl", ".obj", ".ply", ".off"};
  const std::string path = pinch::fuzz::as_file(data + 1, size - 1, kExtensions[data[0] % 4]);
  return pinch::fuzz::accept_or_refuse([&] { pinch::geom::load_part(path, pinch::io::Units::kAuto); });
}
