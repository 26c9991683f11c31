// Little-endian binary STL writer.
#include "pinch/io/stl_writer.h"

#include <cstdint>
#include <cstring>

#include "pinch/core/atomic_file.h"

namespace pinch::io {

void write_stl(const std::string& path, const core::Mesh& mesh, const std::string& header) {
  std::string out(80, ' ');
  std::memcpy(out.data(), header.data(), std::min<std::size_t>(header.size(), 80));
  auto put_u32 = [&](std::uint32_t v) { out.append(reinterpret_cast<const char*>(&v), 4); };
  auto put_f32 = [&](double v) {
    const float f = static_cast<float>(v);
    out.append(reinterpret_cast<const char*>(&f), 4);
  };
  put_u32(static_cast<std::uint32_t>(mesh.triangles.size()));
  for (int t = 0; t < static_cast<int>(mesh.triangles.size()); ++t) {
    const Eigen::Vector3d n = core::face_normal(mesh, t);
    for (int k = 0; k < 3; ++k) put_f32(n[k]);
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 3; ++k) put_f32(mesh.vertices[mesh.triangles[t][c]][k]);
    out.append(2, '\0');
  }
  core::write_file_atomically(path, out);
}

}  // namespace pinch::io
