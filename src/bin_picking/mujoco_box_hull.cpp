// Box against convex mesh for MuJoCo: the separating-axis test over the box's faces and the hull's, and the contact
// points where each shape's vertices are inside the other. MuJoCo 2.2's own test (MPR from the shapes' centres)
// gives a pad straddling two of a part's overlapping convex pieces a normal along the part, not across the pad.
#include <mujoco/mujoco.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <limits>
#include <vector>

namespace pinch::bin_picking {

namespace {

constexpr int kMaxContacts = 16;

struct Projection {
  double lo, hi;
};

// The separating-axis candidates: the box's face normals, the hull's (`face_axes` counts both), and the box's edges
// crossed with the hull's: without those, two edges passing skew to each other are taken for a contact while a gap
// lies between them, and a pad stopped millimetres short of the part.
template <class Rotation>
std::vector<Eigen::Vector3d> candidate_axes(const Rotation& R1, const std::vector<Eigen::Vector3d>& p, const int* f, int nf,
                                            std::size_t& face_axes) {
  using Eigen::Vector3d;
  std::vector<Vector3d> axes{R1.col(0), R1.col(1), R1.col(2)};
  for (int k = 0; k < nf; ++k) {
    const Vector3d n = (p[f[3 * k + 1]] - p[f[3 * k]]).cross(p[f[3 * k + 2]] - p[f[3 * k]]);
    if (n.norm() > 1e-12) axes.push_back(n.normalized());
  }
  face_axes = axes.size();
  // each edge of the closed hull is in two faces, once each way: taken where it runs to the higher vertex
  for (int k = 0; k < nf; ++k)
    for (int e = 0; e < 3; ++e) {
      if (f[3 * k + e] > f[3 * k + (e + 1) % 3]) continue;
      const Vector3d edge = p[f[3 * k + (e + 1) % 3]] - p[f[3 * k + e]];
      for (int b = 0; b < 3; ++b) {
        const Vector3d n = R1.col(b).cross(edge);
        if (n.norm() > 1e-9 * edge.norm()) axes.push_back(n.normalized());
      }
    }
  return axes;
}

int box_hull(const mjModel* m, const mjData* d, mjContact* con, int g_box, int g_mesh, mjtNum margin) {
  using Eigen::Vector3d;
  const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> R1(d->geom_xmat + 9 * g_box), R2(d->geom_xmat + 9 * g_mesh);
  const Vector3d c1(d->geom_xpos + 3 * g_box), c2(d->geom_xpos + 3 * g_mesh), h(m->geom_size + 3 * g_box);
  const int mesh = m->geom_dataid[g_mesh];
  const float* v = m->mesh_vert + 3 * m->mesh_vertadr[mesh];
  const int nv = m->mesh_vertnum[mesh];
  std::vector<Vector3d> p(nv);
  for (int i = 0; i < nv; ++i) p[i] = c2 + R2 * Vector3d(v[3 * i], v[3 * i + 1], v[3 * i + 2]);
  std::size_t face_axes = 0;
  const std::vector<Vector3d> axes = candidate_axes(R1, p, m->mesh_face + 3 * m->mesh_faceadr[mesh], m->mesh_facenum[mesh], face_axes);
  auto hull_on = [&](const Vector3d& n) {
    Projection r{std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
    for (const auto& q : p) r.lo = std::min(r.lo, q.dot(n)), r.hi = std::max(r.hi, q.dot(n));
    return r;
  };
  // the axis of least overlap, pointing from the box to the hull
  double best = std::numeric_limits<double>::infinity();
  Vector3d normal = Vector3d::UnitZ();
  for (const Vector3d& a : axes) {
    const double r = h.x() * std::abs(a.dot(R1.col(0))) + h.y() * std::abs(a.dot(R1.col(1))) + h.z() * std::abs(a.dot(R1.col(2)));
    const Projection hull = hull_on(a);
    const double box_lo = c1.dot(a) - r, box_hi = c1.dot(a) + r;
    const double up = box_hi - hull.lo, down = hull.hi - box_lo;  // overlap with the hull above, or below
    const double overlap = std::min(up, down);
    if (overlap < -margin) return 0;  // separated
    if (overlap < best) best = overlap, normal = up <= down ? a : Vector3d(-a);
  }
  // contact points: hull vertices inside the box, box corners inside the hull, each with its own depth along normal
  const Projection hull = hull_on(normal);
  const double box_top = c1.dot(normal) + h.x() * std::abs(normal.dot(R1.col(0))) + h.y() * std::abs(normal.dot(R1.col(1))) +
                         h.z() * std::abs(normal.dot(R1.col(2)));
  struct Point { Vector3d at; double depth; };
  std::vector<Point> points;
  for (const auto& q : p) {
    const Vector3d local = R1.transpose() * (q - c1);
    if ((local.cwiseAbs() - h).maxCoeff() <= margin) points.push_back({q, box_top - q.dot(normal)});
  }
  for (int k = 0; k < 8; ++k) {
    const Vector3d q = c1 + R1 * Vector3d(k & 1 ? h.x() : -h.x(), k & 2 ? h.y() : -h.y(), k & 4 ? h.z() : -h.z());
    bool inside = true;
    for (std::size_t a = 3; a < face_axes && inside; ++a) inside = q.dot(axes[a]) <= hull_on(axes[a]).hi + margin;
    if (inside) points.push_back({q, q.dot(normal) - hull.lo});
  }
  // a corner of one on the other's surface is found from both sides: once is enough
  for (std::size_t i = 0; i < points.size(); ++i)
    for (std::size_t j = points.size() - 1; j > i; --j)
      if ((points[j].at - points[i].at).squaredNorm() < 1e-12) points.erase(points.begin() + static_cast<long>(j));
  if (points.empty()) points.push_back({c1 + normal * (box_top - c1.dot(normal) - 0.5 * best), best});  // edges crossing
  std::stable_sort(points.begin(), points.end(), [](const Point& a, const Point& b) { return a.depth > b.depth; });
  const int n = std::min<int>(static_cast<int>(points.size()), std::min(kMaxContacts, mjMAXCONPAIR));
  const Vector3d t1 = normal.unitOrthogonal(), t2 = normal.cross(t1);
  for (int i = 0; i < n; ++i) {
    const double depth = std::min(points[i].depth, best + margin);
    const Vector3d mid = points[i].at;
    con[i].dist = -depth;
    for (int k = 0; k < 3; ++k) {
      con[i].pos[k] = mid[k];
      con[i].frame[k] = normal[k];
      con[i].frame[3 + k] = t1[k];
      con[i].frame[6 + k] = t2[k];
    }
  }
  return n;
}

}  // namespace

void use_box_hull_contacts() { mjCOLLISIONFUNC[mjGEOM_BOX][mjGEOM_MESH] = &box_hull; }

}  // namespace pinch::bin_picking
