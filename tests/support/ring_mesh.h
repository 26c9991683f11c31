// A ring (torus) mesh for the tests: the shape of a scanned ring, as fine as a test needs.
#pragma once
#include <cmath>

#include "pinch/core/mesh.h"

namespace pinch::test {

/// A torus of centre-line radius 30 mm and tube radius 8 mm about the z axis, nu x nv quads in two triangles each.
inline core::Mesh ring_mesh(int nu, int nv) {
  core::Mesh m;
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const double u = 2 * M_PI * i / nu, v = 2 * M_PI * j / nv;
      m.vertices.emplace_back((30 + 8 * std::cos(v)) * std::cos(u), (30 + 8 * std::cos(v)) * std::sin(u), 8 * std::sin(v));
    }
  auto at = [&](int i, int j) { return (i % nu) * nv + j % nv; };
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      m.triangles.emplace_back(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      m.triangles.emplace_back(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
  return m;
}

}  // namespace pinch::test
