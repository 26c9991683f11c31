// Camera matrices, the unit cube and overlay text of the draw list.
#include "pinch/render/draw_list.h"

#include <stb/stb_easy_font.h>

#include "pinch/render/colour_map.h"

#include <cmath>
#include <string>

namespace pinch::render {

MeshBatch mesh_batch(const core::Mesh& mesh) {
  MeshBatch b;
  for (const auto& f : mesh.triangles) {
    const Eigen::Vector3d a = mesh.vertices[f[0]], c1 = mesh.vertices[f[1]], c2 = mesh.vertices[f[2]];
    const Eigen::Vector3d n = (c1 - a).cross(c2 - a).normalized();
    for (const auto& v : {a, c1, c2}) {
      b.positions.push_back(v.cast<float>());
      b.normals.push_back(n.cast<float>());
    }
  }
  return b;
}

Eigen::Matrix4d Camera::view() const {
  const Eigen::Vector3d f = (target - eye).normalized(), s = f.cross(up).normalized(), u = s.cross(f);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(eye);
  m(1, 3) = -u.dot(eye);
  m(2, 3) = f.dot(eye);
  return m;
}

Eigen::Matrix4d Camera::projection(double aspect, double n, double f) const {
  const double t = 1.0 / std::tan(fov_deg * M_PI / 360.0);
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  p(0, 0) = t / aspect;
  p(1, 1) = t;
  p(2, 2) = (f + n) / (n - f);
  p(2, 3) = 2 * f * n / (n - f);
  p(3, 2) = -1;
  return p;
}

void Overlay::rect(float x0, float y0, float x1, float y1, const Eigen::Vector4f& c) {
  for (const auto& v : {Eigen::Vector2f(x0, y0), Eigen::Vector2f(x1, y0), Eigen::Vector2f(x1, y1), Eigen::Vector2f(x0, y0),
                        Eigen::Vector2f(x1, y1), Eigen::Vector2f(x0, y1)}) {
    points.push_back(v);
    colours.push_back(c);
  }
}

void Overlay::text(float x, float y, const std::string& s, const Eigen::Vector4f& c, float scale) {
  static char buffer[64 * 1024];
  std::string copy = s;
  const int quads = stb_easy_font_print(0, 0, copy.data(), nullptr, buffer, sizeof buffer);
  // stb_easy_font vertices: x, y, z floats and 4 colour bytes, four per quad
  for (int q = 0; q < quads; ++q) {
    Eigen::Vector2f v[4];
    for (int k = 0; k < 4; ++k) {
      const float* f = reinterpret_cast<const float*>(buffer + (q * 4 + k) * 16);
      v[k] = Eigen::Vector2f(x + f[0] * scale, y + f[1] * scale);
    }
    for (int k : {0, 1, 2, 0, 2, 3}) {
      points.push_back(v[k]);
      colours.push_back(c);
    }
  }
}

MeshBatch unit_cube() {
  MeshBatch m;
  for (int axis = 0; axis < 3; ++axis)
    for (int side : {-1, 1}) {
      Eigen::Vector3f n = Eigen::Vector3f::Zero();
      n[axis] = float(side);
      const Eigen::Vector3f u = Eigen::Vector3f::Unit((axis + 1) % 3) * 0.5f, w = Eigen::Vector3f::Unit((axis + 2) % 3) * 0.5f;
      const Eigen::Vector3f c = n * 0.5f;
      Eigen::Vector3f q[4] = {c - u - w, c + u - w, c + u + w, c - u + w};
      if (side < 0) std::swap(q[1], q[3]);  // counter-clockwise seen from outside
      for (int k : {0, 1, 2, 0, 2, 3}) {
        m.positions.push_back(q[k]);
        m.normals.push_back(n);
      }
    }
  return m;
}

DrawList thin_glyphs(const DrawList& list, std::size_t max_glyphs) {
  const std::size_t glyphs = list.glyph_lines.points.size() / 4;
  if (glyphs <= max_glyphs || max_glyphs == 0) return list;
  const std::size_t stride = (glyphs + max_glyphs - 1) / max_glyphs;
  DrawList thin = list;
  thin.glyph_lines = {};
  for (std::size_t g = 0; g < glyphs; g += stride) {
    thin.glyph_lines.points.insert(thin.glyph_lines.points.end(), list.glyph_lines.points.begin() + 4 * g,
                                   list.glyph_lines.points.begin() + 4 * g + 4);
    thin.glyph_lines.colours.insert(thin.glyph_lines.colours.end(), list.glyph_lines.colours.begin() + 4 * g,
                                    list.glyph_lines.colours.begin() + 4 * g + 4);
  }
  thin.overlay.text(12, 12, "view moving: 1 in " + std::to_string(stride) + " of " + std::to_string(glyphs) + " glyphs",
                    colours::kInk, 1.5f);
  return thin;
}

}  // namespace pinch::render
