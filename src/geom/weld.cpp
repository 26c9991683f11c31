// Grid-hashed vertex welding.
#include "pinch/geom/weld.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <unordered_set>
#include <cstdint>
#include <unordered_map>

namespace pinch::geom {

namespace {
struct CellHash {
  std::size_t operator()(const std::array<long long, 3>& c) const {
    // unsigned: the products wrap by definition (signed overflow, which far-out cells reached, is undefined)
    const auto u = [](long long v) { return static_cast<std::uint64_t>(v); };
    return static_cast<std::size_t>(u(c[0]) * 73856093ULL ^ u(c[1]) * 19349663ULL ^ u(c[2]) * 83492791ULL);
  }
};
struct TriangleHash {
  std::size_t operator()(const std::array<int, 3>& t) const {
    return (static_cast<std::size_t>(t[0]) * 0x9E3779B97F4A7C15ULL) ^ (static_cast<std::size_t>(t[1]) * 0xC2B2AE3D27D4EB4FULL) ^
           static_cast<std::size_t>(t[2]);
  }
};
}  // namespace

WeldResult weld(const core::Mesh& mesh, double relative_tolerance) {
  WeldResult out;
  const double tol = std::max(relative_tolerance * core::bounds(mesh).diagonal(), 1e-12);
  // each cell's kept vertices as a list threaded through `next`, in the order they were kept: a vector per cell
  // cost a scan's millions of cells an allocation each
  std::unordered_map<std::array<long long, 3>, int, CellHash> head;
  head.reserve(mesh.vertices.size());
  std::vector<int> next, tail_of;
  std::vector<int> remap(mesh.vertices.size());
  // cells twice the tolerance wide: a vertex within the tolerance of p lies in p's cell or in the neighbour on the
  // side of each axis p is nearer to, 8 cells to look in rather than 27
  const double cell = 2 * tol;
  auto cell_of = [&](const Eigen::Vector3d& p) {
    return std::array<long long, 3>{static_cast<long long>(std::floor(p.x() / cell)),
                                    static_cast<long long>(std::floor(p.y() / cell)),
                                    static_cast<long long>(std::floor(p.z() / cell))};
  };
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Eigen::Vector3d& p = mesh.vertices[i];
    const auto c = cell_of(p);
    std::array<long long, 3> side;
    for (int a = 0; a < 3; ++a) side[a] = p[a] / cell - static_cast<double>(c[a]) < 0.5 ? -1 : 1;
    int found = -1;
    for (int dx = 0; dx <= 1 && found < 0; ++dx)
      for (int dy = 0; dy <= 1 && found < 0; ++dy)
        for (int dz = 0; dz <= 1 && found < 0; ++dz) {
          auto it = head.find({c[0] + dx * side[0], c[1] + dy * side[1], c[2] + dz * side[2]});
          if (it == head.end()) continue;
          for (int k = it->second; k >= 0; k = next[k])
            if ((out.mesh.vertices[k] - p).norm() <= tol) { found = k; break; }
        }
    if (found < 0) {
      found = static_cast<int>(out.mesh.vertices.size());
      out.mesh.vertices.push_back(p);
      next.push_back(-1);
      tail_of.push_back(found);
      const auto [it, first] = head.try_emplace(c, found);
      if (!first) next[tail_of[it->second]] = found, tail_of[it->second] = found;  // the list's tail, kept at its head
    } else {
      ++out.merged_vertices;
    }
    remap[i] = found;
  }
  std::unordered_set<std::array<int, 3>, TriangleHash> seen;
  seen.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3i f(remap[t[0]], remap[t[1]], remap[t[2]]);
    if (f[0] == f[1] || f[1] == f[2] || f[0] == f[2]) { ++out.degenerate_triangles; continue; }
    std::array<int, 3> key{f[0], f[1], f[2]};
    std::sort(key.begin(), key.end());
    if (!seen.insert(key).second) { ++out.duplicate_triangles; continue; }
    out.mesh.triangles.push_back(f);
  }
  return out;
}

}  // namespace pinch::geom
