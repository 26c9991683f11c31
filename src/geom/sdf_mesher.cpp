// Marching tetrahedra over a Freudenthal (Kuhn) subdivision of a regular grid.
#include "pinch/geom/sdf_mesher.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace pinch::geom {

namespace {
using Sdf = std::function<double(const Eigen::Vector3d&)>;

// f sampled on the grid's nodes, node (i, j, k) at lo + h (i, j, k)
struct Grid {
  Grid(const Sdf& f, const Eigen::Vector3d& lo_, const Eigen::Vector3d& hi, double h_) : lo(lo_), h(h_) {
    nx = static_cast<int>(std::ceil((hi.x() - lo.x()) / h)) + 1;
    ny = static_cast<int>(std::ceil((hi.y() - lo.y()) / h)) + 1;
    nz = static_cast<int>(std::ceil((hi.z() - lo.z()) / h)) + 1;
    val.resize(static_cast<std::size_t>(nx) * ny * nz);
    const double floor_val = 1e-3 * h;  // keeps surface vertices off grid nodes, so no triangle collapses
    for (int k = 0; k < nz; ++k)
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
          double v = f(pos(node(i, j, k)));
          if (std::abs(v) < floor_val) v = v < 0.0 ? -floor_val : floor_val;
          val[node(i, j, k)] = v;
        }
  }
  long long node(int i, int j, int k) const { return (static_cast<long long>(k) * ny + j) * nx + i; }
  Eigen::Vector3d pos(long long id) const {
    const long long i = id % nx, j = (id / nx) % ny, k = id / (static_cast<long long>(nx) * ny);
    return Eigen::Vector3d(lo.x() + i * h, lo.y() + j * h, lo.z() + k * h);
  }
  Eigen::Vector3d lo;
  double h;
  int nx, ny, nz;
  std::vector<double> val;
};

// the surface's triangles in each of a cell's six tetrahedra, a vertex on each grid edge that crosses the zero set
class Marcher {
 public:
  explicit Marcher(const Grid& grid) : g_(grid) {}
  core::Mesh run() {
    for (int k = 0; k + 1 < g_.nz; ++k)
      for (int j = 0; j + 1 < g_.ny; ++j)
        for (int i = 0; i + 1 < g_.nx; ++i) cell(i, j, k);
    return std::move(mesh_);
  }

 private:
  int vertex_on(long long a, long long b) {
    if (a > b) std::swap(a, b);
    const unsigned long long key = static_cast<unsigned long long>(a) * 0x100000000ULL + static_cast<unsigned long long>(b);
    auto it = edge_vertex_.find(key);
    if (it != edge_vertex_.end()) return it->second;
    const double va = g_.val[a], vb = g_.val[b], t = va / (va - vb);
    const int id = static_cast<int>(mesh_.vertices.size());
    mesh_.vertices.push_back(g_.pos(a) + t * (g_.pos(b) - g_.pos(a)));
    edge_vertex_.emplace(key, id);
    return id;
  }
  void emit(int a, int b, int c, const Eigen::Vector3d& outward) {
    const Eigen::Vector3d n = (mesh_.vertices[b] - mesh_.vertices[a]).cross(mesh_.vertices[c] - mesh_.vertices[a]);
    if (n.dot(outward) < 0.0) std::swap(b, c);
    mesh_.triangles.emplace_back(a, b, c);
  }
  void cell(int i, int j, int k) {
    static const int kTets[6][4] = {{0, 1, 3, 7}, {0, 1, 5, 7}, {0, 2, 3, 7}, {0, 2, 6, 7}, {0, 4, 5, 7}, {0, 4, 6, 7}};
    long long corner[8];
    for (int c = 0; c < 8; ++c) corner[c] = g_.node(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1));
    for (const auto& tet : kTets) {
      long long in[4], out[4];
      int n_in = 0, n_out = 0;
      for (int c : tet) (g_.val[corner[c]] < 0.0 ? in[n_in++] : out[n_out++]) = corner[c];
      if (n_in == 0 || n_out == 0) continue;
      Eigen::Vector3d ci = Eigen::Vector3d::Zero(), co = Eigen::Vector3d::Zero();
      for (int q = 0; q < n_in; ++q) ci += g_.pos(in[q]) / n_in;
      for (int q = 0; q < n_out; ++q) co += g_.pos(out[q]) / n_out;
      const Eigen::Vector3d outward = co - ci;
      if (n_in == 1) {
        emit(vertex_on(in[0], out[0]), vertex_on(in[0], out[1]), vertex_on(in[0], out[2]), outward);
      } else if (n_out == 1) {
        emit(vertex_on(out[0], in[0]), vertex_on(out[0], in[1]), vertex_on(out[0], in[2]), outward);
      } else {
        const int ac = vertex_on(in[0], out[0]), ad = vertex_on(in[0], out[1]);
        const int bc = vertex_on(in[1], out[0]), bd = vertex_on(in[1], out[1]);
        emit(ac, ad, bd, outward);
        emit(ac, bd, bc, outward);
      }
    }
  }

  const Grid& g_;
  core::Mesh mesh_;
  std::unordered_map<unsigned long long, int> edge_vertex_;
};

// each vertex moved onto the zero set along the gradient: the linear interpolation is only first-order accurate
void project_to_zero_set(core::Mesh& mesh, const Sdf& f, double h) {
  const double g = 1e-4 * h;
  for (auto& v : mesh.vertices) {
    const Eigen::Vector3d start = v;
    for (int it = 0; it < 3; ++it) {
      const double fv = f(v);
      const Eigen::Vector3d grad((f(v + Eigen::Vector3d(g, 0, 0)) - f(v - Eigen::Vector3d(g, 0, 0))) / (2 * g),
                                 (f(v + Eigen::Vector3d(0, g, 0)) - f(v - Eigen::Vector3d(0, g, 0))) / (2 * g),
                                 (f(v + Eigen::Vector3d(0, 0, g)) - f(v - Eigen::Vector3d(0, 0, g))) / (2 * g));
      const double g2 = grad.squaredNorm();
      if (g2 < 1e-12) break;
      v -= fv * grad / g2;
    }
    // never move further than a third of a cell: keeps thin triangles from folding over
    if ((v - start).norm() > h / 3.0) v = start + (v - start).normalized() * (h / 3.0);
  }
}
}  // namespace

core::Mesh mesh_sdf(const Sdf& f, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double h, const CrossingFaces& crossing_faces) {
  const Grid grid(f, lo, hi, h);
  core::Mesh mesh = Marcher(grid).run();
  const std::vector<Eigen::Vector3d> on_grid_edges = mesh.vertices;
  project_to_zero_set(mesh, f, h);
  // the marching surface never crosses itself, but the moves can make it cross where the zero set bends sharply
  // within a cell (strong noise): the corners of every face found crossing go back to their grid-edge positions
  if (crossing_faces)
    for (bool moved = true; moved;) {
      moved = false;
      for (int t : crossing_faces(mesh))
        for (int c = 0; c < 3; ++c) {
          const int v = mesh.triangles[t][c];
          moved |= mesh.vertices[v] != on_grid_edges[v];
          mesh.vertices[v] = on_grid_edges[v];
        }
    }
  return mesh;
}

}  // namespace pinch::geom
