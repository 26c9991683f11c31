// Grid-hashed vertex welding.
#include "pinch/geom/weld.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <set>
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
}  // namespace

WeldResult weld(const core::Mesh& mesh, double relative_tolerance) {
  WeldResult out;
  const double tol = std::max(relative_tolerance * core::bounds(mesh).diagonal(), 1e-12);
  std::unordered_map<std::array<long long, 3>, std::vector<int>, CellHash> grid;
  std::vector<int> remap(mesh.vertices.size());
  auto cell_of = [&](const Eigen::Vector3d& p) {
    return std::array<long long, 3>{static_cast<long long>(std::floor(p.x() / tol)),
                                    static_cast<long long>(std::floor(p.y() / tol)),
                                    static_cast<long long>(std::floor(p.z() / tol))};
  };
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Eigen::Vector3d& p = mesh.vertices[i];
    const auto c = cell_of(p);
    int found = -1;
    for (int dx = -1; dx <= 1 && found < 0; ++dx)
      for (int dy = -1; dy <= 1 && found < 0; ++dy)
        for (int dz = -1; dz <= 1 && found < 0; ++dz) {
          auto it = grid.find({c[0] + dx, c[1] + dy, c[2] + dz});
          if (it == grid.end()) continue;
          for (int k : it->second)
            if ((out.mesh.vertices[k] - p).norm() <= tol) { found = k; break; }
        }
    if (found < 0) {
      found = static_cast<int>(out.mesh.vertices.size());
      out.mesh.vertices.push_back(p);
      grid[c].push_back(found);
    } else {
      ++out.merged_vertices;
    }
    remap[i] = found;
  }
  std::set<std::array<int, 3>> seen;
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
