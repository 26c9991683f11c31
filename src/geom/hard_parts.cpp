// The hard mesh classes: a pinched edge with zero-area slivers, a double-sided export, a multi-shell inch COLLADA
// hammer, a large open sheet in metres, and a many-toothed gear. Each is built here, not copied from anywhere.
#include "pinch/geom/hard_parts.h"

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <random>
#include <set>

#include "pinch/io/collada_writer.h"
#include "pinch/io/stl_writer.h"

namespace pinch::geom {

namespace {
constexpr double kPi = 3.14159265358979323846;

int add_vertex(core::Mesh& m, const Eigen::Vector3d& p) {
  m.vertices.push_back(p);
  return static_cast<int>(m.vertices.size()) - 1;
}

// an axis-aligned box from lo to hi, each face an n x n grid of quads, wound outwards; face k (0..5: -x +x -y +y
// -z +z) is left out when open_face == k, which leaves an open loop of 4n edges
void add_box(core::Mesh& m, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, int n, int open_face = -1) {
  for (int face = 0; face < 6; ++face) {
    if (face == open_face) continue;
    const int axis = face / 2;
    const bool high = face % 2 == 1;
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    const int base = static_cast<int>(m.vertices.size());
    for (int i = 0; i <= n; ++i)
      for (int j = 0; j <= n; ++j) {
        Eigen::Vector3d p;
        p[axis] = high ? hi[axis] : lo[axis];
        p[u] = lo[u] + (hi[u] - lo[u]) * i / n;
        p[v] = lo[v] + (hi[v] - lo[v]) * j / n;
        add_vertex(m, p);
      }
    auto at = [&](int i, int j) { return base + i * (n + 1) + j; };
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        // (u, v, axis) is right-handed: u x v points along +axis, so the +axis face keeps this order
        Eigen::Vector3i t1(at(i, j), at(i + 1, j), at(i + 1, j + 1)), t2(at(i, j), at(i + 1, j + 1), at(i, j + 1));
        if (!high) std::swap(t1[1], t1[2]), std::swap(t2[1], t2[2]);
        m.triangles.push_back(t1);
        m.triangles.push_back(t2);
      }
  }
}

// every edge of a mesh as its triangles run it, a -> b
std::set<std::pair<int, int>> directed_edges(const core::Mesh& m) {
  std::set<std::pair<int, int>> e;
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k) e.insert({t[k], t[(k + 1) % 3]});
  return e;
}

core::Mesh pinched_edge(const core::Mesh& clean, std::mt19937& rng) {
  core::Mesh m = clean;
  std::uniform_int_distribution<int> pick(0, static_cast<int>(m.triangles.size()) - 1);
  // two zero-area slivers: an edge a -> b of triangle (a, b, c) split at its midpoint s into (a, s, c), (s, b, c),
  // and closed against the untouched neighbour by the sliver (b, s, a), whose three corners are collinear
  for (int k = 0; k < 2; ++k) {
    const int t = pick(rng);
    const Eigen::Vector3i tri = m.triangles[t];
    const int s = add_vertex(m, 0.5 * (m.vertices[tri[0]] + m.vertices[tri[1]]));
    m.triangles[t] = Eigen::Vector3i(tri[0], s, tri[2]);
    m.triangles.emplace_back(s, tri[1], tri[2]);
    m.triangles.emplace_back(tri[1], s, tri[0]);
  }
  // a pinched edge: a thin closed tetrahedron that shares one edge a -> b with the surface (four faces on it),
  // standing out along the face normal
  const auto edges = directed_edges(m);
  const int t = pick(rng);
  const int a = m.triangles[t][0], b = m.triangles[t][1];
  if (!edges.count({b, a})) return m;
  const Eigen::Vector3d pa = m.vertices[a], pb = m.vertices[b];
  const Eigen::Vector3d n = (pb - pa).cross(m.vertices[m.triangles[t][2]] - pa).normalized();
  const Eigen::Vector3d along = (pb - pa).normalized(), side = n.cross(along);
  const double h = 0.05 * core::bounds(clean).diagonal();
  const Eigen::Vector3d mid = 0.5 * (pa + pb) + h * n;
  const int f = add_vertex(m, mid + 0.1 * h * side), g = add_vertex(m, mid - 0.1 * h * side);
  for (Eigen::Vector3i tri : {Eigen::Vector3i(a, b, f), Eigen::Vector3i(b, a, g), Eigen::Vector3i(a, f, g),
                              Eigen::Vector3i(b, g, f)}) {
    // wound outwards: the normal points away from the tetrahedron's centre
    const Eigen::Vector3d c = (pa + pb + m.vertices[f] + m.vertices[g]) / 4;
    const Eigen::Vector3d p0 = m.vertices[tri[0]], p1 = m.vertices[tri[1]], p2 = m.vertices[tri[2]];
    if ((p1 - p0).cross(p2 - p0).dot(p0 - c) < 0) std::swap(tri[1], tri[2]);
    m.triangles.push_back(tri);
  }
  return m;
}

// a scan's floating specks: kSpeckPatches small curved open patches and kSpeckTriangles lone triangles, 5 to
// 15 mm outside the part's box, touching nothing; and one stray triangle stored back to back, a flat closed pillow
// (CGAL's remeshing once crashed on one)
core::Mesh scan_specks(const core::Mesh& clean, std::mt19937& rng) {
  core::Mesh m = clean;
  const core::Bounds b = core::bounds(clean);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::uniform_int_distribution<int> axis_of(0, 2);
  auto outside = [&] {
    const double x = u(rng), y = u(rng), z = u(rng);
    Eigen::Vector3d p = b.min + (b.max - b.min).cwiseProduct(Eigen::Vector3d(x, y, z));
    const int axis = axis_of(rng);
    const double by = 5 + 10 * u(rng);
    p[axis] = u(rng) < 0.5 ? b.min[axis] - by : b.max[axis] + by;
    return p;
  };
  for (int k = 0; k < kSpeckPatches; ++k) {  // 3 x 3 quads on a paraboloid, 3 mm across
    const Eigen::Vector3d c = outside();
    const int base = static_cast<int>(m.vertices.size());
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) {
        const double x = i - 1.5, y = j - 1.5;
        add_vertex(m, c + Eigen::Vector3d(x, y, (x * x + y * y) / 10));
      }
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        const int a = base + 4 * i + j;
        m.triangles.emplace_back(a, a + 4, a + 5), m.triangles.emplace_back(a, a + 5, a + 1);
      }
  }
  for (int k = 0; k < kSpeckTriangles; ++k) {
    const Eigen::Vector3d c = outside();
    m.triangles.emplace_back(add_vertex(m, c), add_vertex(m, c + Eigen::Vector3d(0.5, 0, 0)), add_vertex(m, c + Eigen::Vector3d(0, 0.5, 0)));
  }
  const Eigen::Vector3d far = b.max + Eigen::Vector3d(50, 0, 0);
  const int a = add_vertex(m, far), c = add_vertex(m, far + Eigen::Vector3d(1, 0, 0)), d = add_vertex(m, far + Eigen::Vector3d(0, 1, 0));
  m.triangles.emplace_back(a, c, d), m.triangles.emplace_back(a, d, c);
  return m;
}

// a scanned drinking cup in metres: a revolved thin wall (outer, rim, inner, floor) and a rolled rim, a torus that
// runs through the wall's top as a second, interpenetrating shell
core::Mesh cup_metres() {
  core::Mesh m;
  const int sectors = 64;
  // the wall's profile (r, z) in mm, outside up, over the top, inside down to the floor's centre
  const std::vector<std::pair<double, double>> profile = {{0, 0},     {38, 0},    {40, 2},   {42, 40},  {44, 80},
                                                          {45.5, 136}, {43.5, 136}, {42, 80}, {40, 40},  {38, 4},
                                                          {36, 2.5},  {0, 2.5}};
  // the profile's two rows at r = 0 make fans of zero-area triangles: the poles a scan's revolve leaves
  const int rows = static_cast<int>(profile.size());
  for (const auto& [r, z] : profile)
    for (int j = 0; j < sectors; ++j) {
      const double th = 2 * kPi * j / sectors;
      add_vertex(m, {r * std::cos(th), r * std::sin(th), z});
    }
  auto at = [&](int row, int j) { return row * sectors + j % sectors; };
  for (int i = 0; i + 1 < rows; ++i)
    for (int j = 0; j < sectors; ++j) {
      m.triangles.emplace_back(at(i, j), at(i, j + 1), at(i + 1, j + 1));
      m.triangles.emplace_back(at(i, j), at(i + 1, j + 1), at(i + 1, j));
    }
  // the rolled rim: a torus through the wall's top
  const int tube = 16;
  const int base = static_cast<int>(m.vertices.size());
  for (int j = 0; j < sectors; ++j)
    for (int k = 0; k < tube; ++k) {
      const double th = 2 * kPi * j / sectors, ph = 2 * kPi * k / tube, rr = 45.5 + 2.0 * std::cos(ph);
      add_vertex(m, {rr * std::cos(th), rr * std::sin(th), 134.5 + 2.0 * std::sin(ph)});
    }
  auto tor = [&](int j, int k) { return base + (j % sectors) * tube + k % tube; };
  for (int j = 0; j < sectors; ++j)
    for (int k = 0; k < tube; ++k) {
      m.triangles.emplace_back(tor(j, k), tor(j + 1, k), tor(j + 1, k + 1));
      m.triangles.emplace_back(tor(j, k), tor(j + 1, k + 1), tor(j, k + 1));
    }
  for (auto& v : m.vertices) v *= 1e-3;
  return m;
}

// every face twice, the pair in random order and which winding comes first at random; and a small tetrahedron
// standing on the part's highest vertex by one corner (a closed mesh with a non-manifold vertex)
core::Mesh double_sided(const core::Mesh& clean, double scale, std::mt19937& rng) {
  core::Mesh m{clean.vertices, {}};
  for (auto& v : m.vertices) v *= scale;
  int top = 0;
  for (int i = 1; i < static_cast<int>(m.vertices.size()); ++i)
    if (m.vertices[i].z() > m.vertices[top].z()) top = i;
  const Eigen::Vector3d apex = m.vertices[top];
  const int a = add_vertex(m, apex + Eigen::Vector3d(2, 0, 3)), b = add_vertex(m, apex + Eigen::Vector3d(-1, 1.7, 3)),
            c = add_vertex(m, apex + Eigen::Vector3d(-1, -1.7, 3));
  const std::vector<Eigen::Vector3i> tetra = {{a, b, c}, {top, b, a}, {top, c, b}, {top, a, c}};
  std::bernoulli_distribution coin(0.5);
  std::vector<Eigen::Vector3i> faces = clean.triangles;
  faces.insert(faces.end(), tetra.begin(), tetra.end());
  for (const auto& t : faces) {
    const Eigen::Vector3i back(t[0], t[2], t[1]);
    m.triangles.push_back(coin(rng) ? t : back);
    m.triangles.push_back(m.triangles.back() == t ? back : t);
  }
  return m;
}

// a claw hammer of nine box shells in inches: a handle, a head through it, two claws that share an edge with the
// head and with each other, a grip sleeve open at its end, a neck and a face plate that overlap the head, a wedge
// left open, and the handle stored a second time
core::Mesh hammer_inches() {
  core::Mesh m;
  using V = Eigen::Vector3d;
  add_box(m, V(-0.5, -0.6, 0), V(0.5, 0.6, 13), 6);              // handle
  add_box(m, V(-0.5, -0.6, 0), V(0.5, 0.6, 13), 6);              // the handle again: every face doubled
  add_box(m, V(-0.6, -1.5, 12), V(0.6, 2.5, 13.2), 6);           // head, through the handle's top
  add_box(m, V(-0.4, -3.5, 12.4), V(0.4, -1.5, 13.0), 4);        // first claw: shares the edge y = -1.5, z = 13 with the head
  add_box(m, V(-0.4, -5.0, 13.0), V(0.4, -3.5, 13.4), 4);        // second claw: shares an edge with the first
  add_box(m, V(-0.6, -0.7, 0), V(0.6, 0.7, 4.5), 5, 4);          // grip sleeve, open at the bottom
  add_box(m, V(-0.55, 2.4, 11.9), V(0.55, 3.0, 13.3), 4);        // face plate, overlapping the head
  add_box(m, V(-0.45, -0.9, 11.0), V(0.45, 0.9, 12.2), 4);       // neck, overlapping handle and head
  add_box(m, V(-0.2, -0.3, 12.9), V(0.2, 0.3, 13.5), 3, 5);      // wedge, open at the top
  return m;
}

// an open spherical cap, 470 mm across and 140 mm tall, in metres (a scanned dome or a large sheet)
core::Mesh dome_metres() {
  core::Mesh m;
  const double a = 0.235, h = 0.14, R = (a * a + h * h) / (2 * h);
  const double top = std::asin(a / R);
  const int rings = 32, sectors = 96;
  add_vertex(m, {0, 0, h});
  for (int i = 1; i <= rings; ++i) {
    const double phi = top * i / rings;
    for (int j = 0; j < sectors; ++j) {
      const double th = 2 * kPi * j / sectors;
      add_vertex(m, {R * std::sin(phi) * std::cos(th), R * std::sin(phi) * std::sin(th), h - R + R * std::cos(phi)});
    }
  }
  auto at = [&](int ring, int j) { return 1 + (ring - 1) * sectors + (j % sectors); };
  for (int j = 0; j < sectors; ++j) m.triangles.emplace_back(0, at(1, j), at(1, j + 1));
  for (int i = 1; i < rings; ++i)
    for (int j = 0; j < sectors; ++j) {
      m.triangles.emplace_back(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      m.triangles.emplace_back(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
  return m;
}

// a 32 mm spur gear, 48 teeth, 8 mm thick with a 10 mm bore, 24 profile samples a tooth, the teeth's flanks in
// two rows: about 11,500 triangles, many teeth within the fingers' reach at once
core::Mesh gear_many_teeth() {
  core::Mesh m;
  const int teeth = 48, per_tooth = 24, n = teeth * per_tooth, rows = 2;
  const double tip = 16.0, root = 14.6, bore = 5.0, thick = 8.0;
  auto outer = [&](int k) {
    const double f = static_cast<double>(k % per_tooth) / per_tooth;  // 0..1 across one tooth pitch
    // trapezoid: rise over 0.15, tip to 0.5, fall to 0.65, root to 1
    const double s = f < 0.15 ? f / 0.15 : f < 0.5 ? 1.0 : f < 0.65 ? (0.65 - f) / 0.15 : 0.0;
    return root + (tip - root) * s;
  };
  auto at = [&](double r, double z, int k) {
    const double th = 2 * kPi * k / n;
    return Eigen::Vector3d(r * std::cos(th), r * std::sin(th), z);
  };
  // outer wall rows 0..rows, inner wall bottom and top
  std::vector<int> wall(static_cast<std::size_t>((rows + 1) * n));
  for (int row = 0; row <= rows; ++row)
    for (int k = 0; k < n; ++k) wall[row * n + k] = add_vertex(m, at(outer(k), thick * row / rows, k));
  std::vector<int> in_lo(n), in_hi(n);
  for (int k = 0; k < n; ++k) in_lo[k] = add_vertex(m, at(bore, 0, k)), in_hi[k] = add_vertex(m, at(bore, thick, k));
  for (int k = 0; k < n; ++k) {
    const int k1 = (k + 1) % n;
    for (int row = 0; row < rows; ++row) {
      const int a = wall[row * n + k], b = wall[row * n + k1], c = wall[(row + 1) * n + k1], d = wall[(row + 1) * n + k];
      m.triangles.emplace_back(a, b, c), m.triangles.emplace_back(a, c, d);
    }
    m.triangles.emplace_back(in_lo[k], in_hi[k1], in_lo[k1]), m.triangles.emplace_back(in_lo[k], in_hi[k], in_hi[k1]);
    const int ob = wall[k], ob1 = wall[k1], ot = wall[rows * n + k], ot1 = wall[rows * n + k1];
    m.triangles.emplace_back(in_lo[k], in_lo[k1], ob1), m.triangles.emplace_back(in_lo[k], ob1, ob);        // bottom, -z
    m.triangles.emplace_back(in_hi[k], ot, ot1), m.triangles.emplace_back(in_hi[k], ot1, in_hi[k1]);        // top, +z
  }
  return m;
}
}  // namespace

std::vector<HardPart> hard_parts(const core::Mesh& conrod, const core::Mesh& hex_nut, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<HardPart> out;
  out.push_back({"conrod_pinched_edge", pinched_edge(conrod, rng), "mm", "stl",
                 "the con-rod with a thin tetrahedron pinched onto one edge (a non-manifold edge) and two zero-area "
                 "slivers closing split edges"});
  {
    std::mt19937 cup_rng(seed);
    out.push_back({"cup_rolled_rim_metres", pinched_edge(cup_metres(), cup_rng), "m", "stl",
                   "a 91 mm cup in metres: a thin revolved wall with zero-area fans at its poles, a rolled rim through "
                   "its top, a pinched edge and two zero-area slivers"});
  }
  out.push_back({"coupling_double_sided", double_sided(hex_nut, 6.0, rng), "mm", "stl",
                 "the hex nut at 6x (a 60 mm coupling) and a tetrahedron on one corner of it, every face stored twice, the pairs' "
                 "order and winding at random"});
  out.push_back({"hammer_inch", hammer_inches(), "in", "dae",
                 "a claw hammer of nine box shells in inches (COLLADA unit tag): interpenetrating, open loops, shared "
                 "edges, one shell doubled"});
  out.push_back({"dome_sheet_metres", dome_metres(), "m", "stl", "an open spherical cap 470 mm across and 140 mm tall, in metres"});
  out.push_back({"conrod_scan_specks", scan_specks(conrod, rng), "mm", "stl",
                 "the con-rod among a scan's floating specks: " + std::to_string(kSpeckPatches) + " small curved patches and " +
                     std::to_string(kSpeckTriangles) + " lone triangles around it, and a stray triangle stored back to back"});
  out.push_back({"gear_many_teeth", gear_many_teeth(), "mm", "stl", "a 32 mm spur gear with 48 teeth, 8 mm thick, finely meshed"});
  return out;
}

std::string write_hard_part(const HardPart& h, const std::string& dir) {
  const std::string file = (std::filesystem::path(dir) / (h.name + "." + h.format)).string();
  if (h.format == "dae") {
    // COLLADA's <unit>: its name and its length in metres
    const bool inch = h.units == "in", metre = h.units == "m";
    io::write_collada(file, h.mesh, inch ? "inch" : metre ? "meter" : "millimeter", inch ? 0.0254 : metre ? 1.0 : 0.001);
  } else {
    io::write_stl(file, h.mesh, "pinch " + h.name + ", " + h.units);
  }
  return file;
}

}  // namespace pinch::geom
