// The messy variants: each one damage done to a copy of the clean mesh.
#include "pinch/geom/messy_variants.h"

#include <algorithm>
#include <array>
#include <random>

namespace pinch::geom {

namespace {
Eigen::Vector3d centroid(const core::Mesh& m, const Eigen::Vector3i& t) {
  return (m.vertices[t[0]] + m.vertices[t[1]] + m.vertices[t[2]]) / 3.0;
}

// faces within `radius` of a face's centroid, removed around `count` faces picked at random
core::Mesh punched(const core::Mesh& m, int count, double radius, std::mt19937& rng) {
  std::vector<bool> drop(m.triangles.size(), false);
  std::uniform_int_distribution<std::size_t> pick(0, m.triangles.size() - 1);
  for (int k = 0; k < count; ++k) {
    const Eigen::Vector3d c = centroid(m, m.triangles[pick(rng)]);
    int dropped = 0;
    for (std::size_t t = 0; t < m.triangles.size(); ++t)
      if ((centroid(m, m.triangles[t]) - c).norm() <= radius) drop[t] = true, ++dropped;
    if (dropped == 0) drop[pick(rng)] = true;
  }
  core::Mesh out{m.vertices, {}};
  for (std::size_t t = 0; t < m.triangles.size(); ++t)
    if (!drop[t]) out.triangles.push_back(m.triangles[t]);
  return out;
}
}  // namespace

std::vector<MessyVariant> messy_variants(const core::Mesh& clean, unsigned seed) {
  std::mt19937 rng(seed);
  const core::Bounds b = core::bounds(clean);
  std::vector<MessyVariant> out;

  core::Mesh doubled = clean;
  for (const auto& t : clean.triangles) doubled.triangles.emplace_back(t[0], t[2], t[1]);
  out.push_back({"doubled_faces", doubled, "mm", "every face stored twice, once per winding (a double-sided export)"});

  out.push_back({"punched_holes", punched(clean, 3, 0.02 * b.diagonal(), rng), "mm",
                 "three patches of faces within 2 % of the diagonal removed"});

  core::Mesh cut{clean.vertices, {}};
  const double z_cut = b.max.z() - 0.03 * b.size().z();
  for (const auto& t : clean.triangles)
    if (centroid(clean, t).z() < z_cut) cut.triangles.push_back(t);
  out.push_back({"cut_open", cut, "mm", "the faces above 97 % of the height removed: an open shell"});

  core::Mesh shuffled = clean;
  std::shuffle(shuffled.triangles.begin(), shuffled.triangles.end(), rng);
  std::bernoulli_distribution flip(1.0 / 3.0);
  for (auto& t : shuffled.triangles)
    if (flip(rng)) std::swap(t[1], t[2]);
  out.push_back({"shuffled_winding", shuffled, "mm", "faces shuffled, a third of them reversed"});

  core::Mesh unshared;
  std::uniform_real_distribution<double> jitter(-1e-9 * b.diagonal(), 1e-9 * b.diagonal());
  for (const auto& t : clean.triangles) {
    const int base = static_cast<int>(unshared.vertices.size());
    for (int k = 0; k < 3; ++k) {
      // one draw per declarator (argument order is the compiler's); the order gcc used, right to left
      const double jz = jitter(rng), jy = jitter(rng), jx = jitter(rng);
      unshared.vertices.push_back(clean.vertices[t[k]] + Eigen::Vector3d(jx, jy, jz));
    }
    unshared.triangles.emplace_back(base, base + 1, base + 2);
  }
  out.push_back({"unshared_vertices", unshared, "mm", "every face with its own three vertices, moved by up to 1e-9 of the diagonal"});

  // every other face cut in two at the midpoint of its first edge, the neighbour across that edge left whole
  core::Mesh t_junctions = clean;
  t_junctions.triangles.clear();
  for (std::size_t i = 0; i < clean.triangles.size(); ++i) {
    const auto& t = clean.triangles[i];
    if (i % 2 == 1) { t_junctions.triangles.push_back(t); continue; }
    const int mid = static_cast<int>(t_junctions.vertices.size());
    t_junctions.vertices.push_back(0.5 * (clean.vertices[t[0]] + clean.vertices[t[1]]));
    t_junctions.triangles.emplace_back(t[0], mid, t[2]);
    t_junctions.triangles.emplace_back(mid, t[1], t[2]);
  }
  out.push_back({"t_junctions", t_junctions, "mm",
                 "every other face cut in two at an edge's midpoint, its neighbour there left whole (T-junctions)"});

  for (const auto& [name, unit, scale] : {std::tuple{"inches", "in", 1 / 25.4}, std::tuple{"metres", "m", 1e-3}}) {
    core::Mesh scaled = clean;
    for (auto& v : scaled.vertices) v *= scale;
    out.push_back({name, scaled, unit, std::string("the clean part in ") + name});
  }
  return out;
}

core::Mesh subdivided(core::Mesh m, int levels) {
  for (int l = 0; l < levels; ++l) {
    core::Mesh out;
    out.vertices.reserve(12 * m.triangles.size());
    out.triangles.reserve(4 * m.triangles.size());
    for (const auto& t : m.triangles) {
      const Eigen::Vector3d a = m.vertices[t[0]], b = m.vertices[t[1]], c = m.vertices[t[2]];
      const Eigen::Vector3d ab = 0.5 * (a + b), bc = 0.5 * (b + c), ca = 0.5 * (c + a);
      for (const auto& tri : {std::array{a, ab, ca}, std::array{ab, b, bc}, std::array{ca, bc, c}, std::array{ab, bc, ca}}) {
        const int base = static_cast<int>(out.vertices.size());
        out.vertices.insert(out.vertices.end(), tri.begin(), tri.end());
        out.triangles.emplace_back(base, base + 1, base + 2);
      }
    }
    m = std::move(out);
  }
  return m;
}

}  // namespace pinch::geom
