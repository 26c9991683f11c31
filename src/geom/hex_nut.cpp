// The hex nut: two annular caps zipped between the hexagon and the bore polygon, and the two side walls.
#include "pinch/geom/hex_nut.h"

#include <cmath>

namespace pinch::geom {

core::Mesh make_hex_nut_mesh(const HexNutSpec& spec) {
  core::Mesh m;
  const double corner = spec.across_flats / std::sqrt(3.0);  // centre to corner
  const int n = spec.bore_segments, per_side = n / 6;
  const double h = spec.thickness / 2, r = spec.bore / 2;
  // vertices: hexagon corners at 30 + 60k degrees (so flats face +-y), bore points at 360 j / n degrees; z = -h, +h
  auto add = [&](double a, double radius, double z) {
    m.vertices.emplace_back(radius * std::cos(a), radius * std::sin(a), z);
    return static_cast<int>(m.vertices.size()) - 1;
  };
  int hex[2][6], bore[2][64];
  for (int s = 0; s < 2; ++s) {
    const double z = s ? h : -h;
    for (int k = 0; k < 6; ++k) hex[s][k] = add(M_PI / 6 + k * M_PI / 3, corner, z);
    for (int j = 0; j < n; ++j) bore[s][j] = add(2 * M_PI * j / n + M_PI / 6, r, z);
  }
  auto tri = [&](int a, int b, int c, bool up) {
    if (up) m.triangles.emplace_back(a, b, c);
    else m.triangles.emplace_back(a, c, b);
  };
  for (int s = 0; s < 2; ++s) {
    const bool up = s == 1;  // the top cap faces +z, the bottom one -z
    // the annulus between hexagon side k (corners k, k+1) and its per_side bore segments
    for (int k = 0; k < 6; ++k) {
      const int c0 = hex[s][k], c1 = hex[s][(k + 1) % 6];
      for (int j = 0; j < per_side; ++j) {
        const int b0 = bore[s][(k * per_side + j) % n], b1 = bore[s][(k * per_side + j + 1) % n];
        tri(b0, j < per_side / 2 ? c0 : c1, b1, up);
      }
      tri(c0, c1, bore[s][(k * per_side + per_side / 2) % n], up);
    }
  }
  for (int k = 0; k < 6; ++k) {  // outer walls face outwards
    const int a = hex[0][k], b = hex[0][(k + 1) % 6], c = hex[1][(k + 1) % 6], d = hex[1][k];
    m.triangles.emplace_back(a, b, c);
    m.triangles.emplace_back(a, c, d);
  }
  for (int j = 0; j < n; ++j) {  // bore walls face the axis
    const int a = bore[0][j], b = bore[0][(j + 1) % n], c = bore[1][(j + 1) % n], d = bore[1][j];
    m.triangles.emplace_back(a, c, b);
    m.triangles.emplace_back(a, d, c);
  }
  return m;
}

}  // namespace pinch::geom
