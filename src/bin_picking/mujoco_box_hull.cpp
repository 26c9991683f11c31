// Box against convex mesh for MuJoCo: the separating-axis test over the box's faces, the hull's and their edges'
// crossings, and the contact points of the two faces that meet (clipped against each other), or else of each shape's
// vertices inside the other. MuJoCo 2.2's own test (MPR from the shapes' centres)
// gives a pad straddling two of a part's overlapping convex pieces a normal along the part, not across the pad.
#include <mujoco/mujoco.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <limits>
#include <vector>

#include "pinch/geom/convex_hull_2d.h"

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

struct Point {
  Eigen::Vector3d at;
  double depth;
};

// The box and the hull in world coordinates, and the hull's triangles.
struct Shapes {
  Eigen::Matrix3d R1;
  Eigen::Vector3d c1, h;
  std::vector<Eigen::Vector3d> p;
  const int* f;
  int nf;
};

Projection hull_on(const Shapes& s, const Eigen::Vector3d& n) {
  Projection r{std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  for (const auto& q : s.p) r.lo = std::min(r.lo, q.dot(n)), r.hi = std::max(r.hi, q.dot(n));
  return r;
}

double box_radius(const Shapes& s, const Eigen::Vector3d& a) {
  return s.h.x() * std::abs(a.dot(s.R1.col(0))) + s.h.y() * std::abs(a.dot(s.R1.col(1))) + s.h.z() * std::abs(a.dot(s.R1.col(2)));
}

// Hull vertices inside the box and box corners inside the hull, each with its own depth along the normal: the
// contacts where the faces do not face each other (an edge or a corner first).
// `on`: the hull's projection on each of `axes`.
std::vector<Point> vertex_contacts(const Shapes& s, const std::vector<Eigen::Vector3d>& axes, const std::vector<Projection>& on,
                                   std::size_t face_axes, const Eigen::Vector3d& normal, mjtNum margin) {
  using Eigen::Vector3d;
  const Projection hull = hull_on(s, normal);
  const double box_top = s.c1.dot(normal) + box_radius(s, normal);
  std::vector<Point> points;
  for (const auto& q : s.p) {
    const Vector3d local = s.R1.transpose() * (q - s.c1);
    if ((local.cwiseAbs() - s.h).maxCoeff() <= margin) points.push_back({q, box_top - q.dot(normal)});
  }
  for (int k = 0; k < 8; ++k) {
    const Vector3d q = s.c1 + s.R1 * Vector3d(k & 1 ? s.h.x() : -s.h.x(), k & 2 ? s.h.y() : -s.h.y(), k & 4 ? s.h.z() : -s.h.z());
    bool inside = true;
    for (std::size_t a = 3; a < face_axes && inside; ++a) inside = q.dot(axes[a]) <= on[a].hi + margin;
    if (inside) points.push_back({q, q.dot(normal) - hull.lo});
  }
  return points;
}

using Polygon = std::vector<Eigen::Vector2d>;

// Sutherland-Hodgman, one edge: the part of `subject` where the affine `side` is not negative
template <class Side>
Polygon clip_half_plane(const Polygon& subject, const Side& side) {
  Polygon kept;
  for (std::size_t i = 0; i < subject.size(); ++i) {
    const Eigen::Vector2d& u = subject[i];
    const Eigen::Vector2d& w = subject[(i + 1) % subject.size()];
    const double su = side(u), sw = side(w);
    if (su >= 0) kept.push_back(u);
    if ((su >= 0) != (sw >= 0)) kept.push_back(u + (w - u) * (su / (su - sw)));
  }
  return kept;
}

double left_of(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& x) {
  return (b - a).x() * (x - a).y() - (b - a).y() * (x - a).x();
}

// the part of `subject` inside the convex counter-clockwise `clip`
Polygon clip_polygon(Polygon subject, const Polygon& clip) {
  for (std::size_t e = 0; e < clip.size() && !subject.empty(); ++e)
    subject = clip_half_plane(subject, [&](const Eigen::Vector2d& x) { return left_of(clip[e], clip[(e + 1) % clip.size()], x); });
  return subject;
}

// A patch pressed evenly: the centres of a kGrid x kGrid grid over its bounds that lie inside it, or its corners
// where it is too thin to hold three. Its corners alone would resist turning as if all the pressure sat at the rim.
Polygon patch_points(const Polygon& patch) {
  constexpr int kGrid = 4;
  if (patch.size() < 3) return patch;
  Eigen::Vector2d lo = patch[0], hi = patch[0];
  for (const auto& x : patch) lo = lo.cwiseMin(x), hi = hi.cwiseMax(x);
  Polygon inside;
  for (int i = 0; i < kGrid; ++i)
    for (int j = 0; j < kGrid; ++j) {
      const Eigen::Vector2d x = lo + (hi - lo).cwiseProduct(Eigen::Vector2d(i + 0.5, j + 0.5) / kGrid);
      bool in = true;
      for (std::size_t e = 0; e < patch.size() && in; ++e) in = left_of(patch[e], patch[(e + 1) % patch.size()], x) >= 0;
      if (in) inside.push_back(x);
    }
  return inside.size() >= 3 ? inside : patch;
}

// The hull's face turned most against the normal: every triangle in its plane, as a polygon's corners.
std::vector<Eigen::Vector3d> incident_face(const Shapes& s, const Eigen::Vector3d& normal, Eigen::Vector3d& face_normal) {
  using Eigen::Vector3d;
  Vector3d centre = Vector3d::Zero();
  for (const auto& q : s.p) centre += q / static_cast<double>(s.p.size());
  std::vector<Vector3d> n(s.nf, Vector3d::Zero());
  int worst = -1;
  for (int k = 0; k < s.nf; ++k) {
    const Vector3d& a = s.p[s.f[3 * k]];
    const Vector3d m = (s.p[s.f[3 * k + 1]] - a).cross(s.p[s.f[3 * k + 2]] - a);
    if (m.norm() < 1e-15) continue;
    n[k] = m.dot(a - centre) < 0 ? Vector3d(-m.normalized()) : Vector3d(m.normalized());  // outward, whichever the winding
    if (worst < 0 || n[k].dot(normal) < n[worst].dot(normal)) worst = k;
  }
  std::vector<Vector3d> corners;
  if (worst < 0) return corners;
  face_normal = n[worst];
  const double offset = face_normal.dot(s.p[s.f[3 * worst]]), extent = (s.h.norm() + (s.p[0] - centre).norm());
  for (int k = 0; k < s.nf; ++k)
    if (n[k].dot(face_normal) > 1.0 - 1e-6 && std::abs(n[k].dot(s.p[s.f[3 * k]]) - offset) < 1e-6 * extent)
      for (int e = 0; e < 3; ++e) corners.push_back(s.p[s.f[3 * k + e]]);
  return corners;
}

// Face against face: the box's face turned most along the normal clipped against the hull's face turned most
// against it, so that a pad flat on a piece touches it over the patch they share and not only at the corners one
// of them has inside the other (a pad overhanging a piece's edge touched at one point, and the part turned on it).
std::vector<Point> face_contacts(const Shapes& s, const Eigen::Vector3d& normal, mjtNum margin) {
  using Eigen::Vector2d;
  using Eigen::Vector3d;
  int b = 0;
  for (int k = 1; k < 3; ++k)
    if (std::abs(s.R1.col(k).dot(normal)) > std::abs(s.R1.col(b).dot(normal))) b = k;
  const Vector3d box_n = s.R1.col(b).dot(normal) > 0 ? Vector3d(s.R1.col(b)) : Vector3d(-s.R1.col(b));
  const Vector3d box_at = s.c1 + box_n * s.h[b];
  Vector3d hull_n = Vector3d::Zero();
  const std::vector<Vector3d> corners = incident_face(s, normal, hull_n);
  constexpr double kSteepest = 0.2;  // faces seen this edge-on along the normal are an edge, not a face
  if (corners.size() < 3 || box_n.dot(normal) < kSteepest || -hull_n.dot(normal) < kSteepest) return {};
  const int u = (b + 1) % 3, v = (b + 2) % 3;
  const Vector3d t1 = (s.R1.col(u) - normal * normal.dot(s.R1.col(u))).normalized(), t2 = normal.cross(t1);  // the pad's own axes
  auto flat = [&](const Vector3d& x) { return Vector2d(x.dot(t1), x.dot(t2)); };
  Polygon box_face, hull_face;
  constexpr int kCorner[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  for (const auto& c : kCorner) box_face.push_back(flat(box_at + s.R1.col(u) * (c[0] * s.h[u]) + s.R1.col(v) * (c[1] * s.h[v])));
  for (const auto& c : corners) hull_face.push_back(flat(c));
  // each face's height along the normal over the plane: the depth between them is affine, so the patch where they
  // overlap is clipped once more where it is deeper than -margin
  auto at_box = [&](const Vector3d& on) { return box_n.dot(box_at - on) / box_n.dot(normal); };
  auto at_hull = [&](const Vector3d& on) { return hull_n.dot(corners[0] - on) / hull_n.dot(normal); };
  auto lift = [&](const Vector2d& x) { return Vector3d(t1 * x.x() + t2 * x.y()); };
  const Polygon patch = clip_half_plane(clip_polygon(geom::convex_hull_2d(hull_face), geom::convex_hull_2d(box_face)), [&](const Vector2d& x) {
    return at_box(lift(x)) - at_hull(lift(x)) + margin;
  });
  std::vector<Point> points;
  for (const Vector2d& x : patch_points(patch)) {
    const Vector3d on = lift(x);
    points.push_back({on + normal * (0.5 * (at_box(on) + at_hull(on))), at_box(on) - at_hull(on)});
  }
  return points;
}

int box_hull(const mjModel* m, const mjData* d, mjContact* con, int g_box, int g_mesh, mjtNum margin) {
  using Eigen::Vector3d;
  const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> R1(d->geom_xmat + 9 * g_box), R2(d->geom_xmat + 9 * g_mesh);
  const Vector3d c2(d->geom_xpos + 3 * g_mesh);
  const int mesh = m->geom_dataid[g_mesh];
  const float* v = m->mesh_vert + 3 * m->mesh_vertadr[mesh];
  Shapes s{R1, Vector3d(d->geom_xpos + 3 * g_box), Vector3d(m->geom_size + 3 * g_box), std::vector<Vector3d>(m->mesh_vertnum[mesh]),
           m->mesh_face + 3 * m->mesh_faceadr[mesh], m->mesh_facenum[mesh]};
  for (std::size_t i = 0; i < s.p.size(); ++i) s.p[i] = c2 + R2 * Vector3d(v[3 * i], v[3 * i + 1], v[3 * i + 2]);
  std::size_t face_axes = 0;
  const std::vector<Vector3d> axes = candidate_axes(s.R1, s.p, s.f, s.nf, face_axes);
  // the axis of least overlap, pointing from the box to the hull
  double best = std::numeric_limits<double>::infinity();
  Vector3d normal = Vector3d::UnitZ();
  std::vector<Projection> on(axes.size());
  for (std::size_t k = 0; k < axes.size(); ++k) {
    const Vector3d& a = axes[k];
    const double r = box_radius(s, a);
    const Projection hull = on[k] = hull_on(s, a);
    const double up = s.c1.dot(a) + r - hull.lo, down = hull.hi - (s.c1.dot(a) - r);  // overlap with the hull above, or below
    const double overlap = std::min(up, down);
    if (overlap < -margin) return 0;  // separated
    if (overlap < best) best = overlap, normal = up <= down ? a : Vector3d(-a);
  }
  std::vector<Point> points = face_contacts(s, normal, margin);
  if (points.empty()) points = vertex_contacts(s, axes, on, face_axes, normal, margin);
  // a corner of one on the other's surface is found from both sides: once is enough
  for (std::size_t i = 0; i < points.size(); ++i)
    for (std::size_t j = points.size() - 1; j > i; --j)
      if ((points[j].at - points[i].at).squaredNorm() < 1e-12) points.erase(points.begin() + static_cast<long>(j));
  const double box_top = s.c1.dot(normal) + box_radius(s, normal);
  if (points.empty()) points.push_back({s.c1 + normal * (box_top - s.c1.dot(normal) - 0.5 * best), best});  // edges crossing
  const Vector3d t1 = normal.unitOrthogonal(), t2 = normal.cross(t1);
  // A patch's points carry its torsion, so the pads' own torsional coefficient is negligible (mujoco_pick.cpp). A
  // contact at one point is the soft pad's disc of radius a (the pads' rolling coefficient): four points at (2/3)a
  // around it resist turning by (2/3)·μ·N·a, as the load measure's disc does.
  if (points.size() == 1 && m->geom_condim[g_box] == 6) {
    const double r = 2.0 / 3.0 * m->geom_friction[3 * g_box + 2];
    const Point centre = points[0];
    points.clear();
    for (const Vector3d& t : {t1, t2, Vector3d(-t1), Vector3d(-t2)}) points.push_back({centre.at + t * r, centre.depth});
  }
  std::stable_sort(points.begin(), points.end(), [](const Point& a, const Point& b) { return a.depth > b.depth; });
  const int n = std::min<int>(static_cast<int>(points.size()), std::min(kMaxContacts, mjMAXCONPAIR));
  for (int i = 0; i < n; ++i) {
    con[i].dist = -std::min(points[i].depth, best + margin);
    for (int k = 0; k < 3; ++k) {
      con[i].pos[k] = points[i].at[k];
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
