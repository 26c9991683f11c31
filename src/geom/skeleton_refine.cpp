// Straight-run merging and principal-axis skeletons: plain geometry on the skeleton and the solid, no CGAL.
#include "pinch/geom/skeleton_refine.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <vector>

#include "pinch/geom/inside.h"

namespace pinch::geom {

namespace {
// a direction's sign fixed by the geometry, not by a solver: its largest component positive
Eigen::Vector3d sign_fixed(const Eigen::Vector3d& e) {
  int big = 0;
  for (int j = 1; j < 3; ++j)
    if (std::abs(e[j]) > std::abs(e[big]) + 1e-12) big = j;
  return e[big] < 0 ? Eigen::Vector3d(-e) : e;
}

double distance_to_segment(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double t = ab.squaredNorm() > 0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

// principal axes (columns, largest spread first) of the solid's surface, area-weighted about the centre of mass,
// and their spreads (the covariance's eigenvalues, same order)
Eigen::Matrix3d principal_axes(const core::Mesh& m, const Eigen::Vector3d& c, Eigen::Vector3d* spread = nullptr) {
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  // each triangle's exact second moment, A/12 (sum of p p^T + (sum of p)(sum of p)^T), so that the axes do not
  // depend on how the surface is cut into triangles (corner-lumped weights put a cube's first axis on a diagonal)
  for (int t = 0; t < static_cast<int>(m.triangles.size()); ++t) {
    const auto& f = m.triangles[t];
    const double a = core::face_area(m, t);
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d d = m.vertices[f[k]] - c;
      cov += a / 12.0 * d * d.transpose();
      sum += d;
    }
    cov += a / 12.0 * sum * sum.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
  Eigen::Matrix3d axes;
  for (int k = 0; k < 3; ++k) {
    axes.col(k) = sign_fixed(es.eigenvectors().col(2 - k));
    if (spread) (*spread)[k] = es.eigenvalues()[2 - k];
  }
  return axes;
}

std::pair<double, double> span_along(const core::Mesh& m, const Eigen::Vector3d& c, const Eigen::Vector3d& e) {
  double lo = 0, hi = 0;
  for (const auto& v : m.vertices) lo = std::min(lo, (v - c).dot(e)), hi = std::max(hi, (v - c).dot(e));
  return {lo, hi};
}

// spreads this close are one eigenspace: the solver's axis within it is rounding noise
constexpr double kSameSpread = 0.95;
// a face within 5 degrees of parallel to an axis is one a pinch across that axis meets square on
const double kParallelFace = std::sin(5.0 * M_PI / 180.0);
// face normals within 5 degrees of one already tried are the same candidate
const double kSameDirection = std::cos(5.0 * M_PI / 180.0);
constexpr int kMostCandidateNormals = 32;

// the area of the faces parallel to `d` (within kParallelFace): the faces pinches across it meet square on
double parallel_area(const std::vector<Eigen::Vector3d>& normal, const std::vector<double>& area, const Eigen::Vector3d& d) {
  double sum = 0;
  for (std::size_t t = 0; t < normal.size(); ++t)
    if (std::abs(normal[t].dot(d)) < kParallelFace) sum += area[t];
  return sum;
}

// A part whose two largest spreads are equal (a cube, a puck, a hex nut) has no first principal axis: the solver's
// pick is rounding noise, and a cube's came out along a body diagonal, where every pinch meets faces at 35 degrees
// and nothing holds. The largest faces' normals that lie in that eigenspace are tried instead; one with twice the
// solver's axis's parallel face area replaces it as the first axis.
Eigen::Matrix3d settle_first_axis(const core::Mesh& m, Eigen::Matrix3d axes, const Eigen::Vector3d& spread) {
  if (spread[1] < kSameSpread * spread[0]) return axes;
  const bool all_three = spread[2] >= kSameSpread * spread[0];
  // each face's normal and area once: every candidate's parallel area reads them all
  std::vector<int> faces(m.triangles.size());
  std::vector<Eigen::Vector3d> normal(m.triangles.size());
  std::vector<double> area(m.triangles.size());
  for (int t = 0; t < static_cast<int>(faces.size()); ++t)
    faces[t] = t, normal[t] = core::face_normal(m, t), area[t] = core::face_area(m, t);
  std::stable_sort(faces.begin(), faces.end(), [&](int a, int b) { return area[a] > area[b]; });
  std::vector<Eigen::Vector3d> tried;
  Eigen::Vector3d best = axes.col(0);
  double best_area = parallel_area(normal, area, best);
  const double solver_area = best_area;
  for (int t : faces) {
    if (static_cast<int>(tried.size()) == kMostCandidateNormals) break;
    const Eigen::Vector3d n = sign_fixed(normal[t]);
    if (!n.allFinite() || (!all_three && std::abs(n.dot(axes.col(2))) >= kParallelFace)) continue;
    if (std::any_of(tried.begin(), tried.end(), [&](const Eigen::Vector3d& e) { return std::abs(e.dot(n)) > kSameDirection; }))
      continue;
    tried.push_back(n);
    if (const double a = parallel_area(normal, area, n); a > best_area) best = n, best_area = a;
  }
  if (best_area >= 2 * solver_area && best_area > 0) axes.col(0) = best;
  return axes;
}
}  // namespace

int merge_straight_runs(core::Skeleton& s, double tolerance, double max_turn_rad) {
  int removed = 0;
  for (bool again = true; again;) {
    again = false;
    std::vector<std::vector<int>> at(s.nodes.size());
    for (int i = 0; i < static_cast<int>(s.segments.size()); ++i)
      for (int k : s.segments[i]) at[k].push_back(i);
    for (int n = 0; n < static_cast<int>(s.nodes.size()) && !again; ++n) {
      if (at[n].size() != 2) continue;
      const auto& s0 = s.segments[at[n][0]];
      const auto& s1 = s.segments[at[n][1]];
      const int a = s0[0] == n ? s0[1] : s0[0], b = s1[0] == n ? s1[1] : s1[0];
      if (a == b) continue;  // a two-segment loop
      const Eigen::Vector3d u = (s.nodes[n] - s.nodes[a]).normalized(), w = (s.nodes[b] - s.nodes[n]).normalized();
      if (std::acos(std::clamp(u.dot(w), -1.0, 1.0)) > max_turn_rad) continue;
      if (distance_to_segment(s.nodes[n], s.nodes[a], s.nodes[b]) > tolerance) continue;
      const int keep = std::min(at[n][0], at[n][1]), drop = std::max(at[n][0], at[n][1]);
      s.segments[keep] = {a, b};
      s.segments.erase(s.segments.begin() + drop);
      ++removed;
      again = true;
    }
  }
  // drop nodes no segment uses, keeping the order of the rest
  std::vector<int> index(s.nodes.size(), -1);
  for (const auto& seg : s.segments)
    for (int k : seg) index[k] = 0;
  std::vector<Eigen::Vector3d> nodes;
  for (std::size_t i = 0; i < s.nodes.size(); ++i)
    if (index[i] == 0) index[i] = static_cast<int>(nodes.size()), nodes.push_back(s.nodes[i]);
  for (auto& seg : s.segments) seg = {index[seg[0]], index[seg[1]]};
  s.nodes = std::move(nodes);
  return removed;
}

Eigen::Vector3d principal_extents(const core::Mesh& solid, const Eigen::Vector3d& c) {
  const Eigen::Matrix3d axes = principal_axes(solid, c);
  Eigen::Vector3d out;
  for (int k = 0; k < 3; ++k) {
    const auto [lo, hi] = span_along(solid, c, axes.col(k));
    out[k] = hi - lo;
  }
  std::sort(out.data(), out.data() + 3, std::greater<double>());
  return out;
}

core::Skeleton principal_axes_skeleton(const core::Mesh& solid, const Eigen::Vector3d& c, double delta_d) {
  Eigen::Vector3d spread;
  const Eigen::Matrix3d axes = settle_first_axis(solid, principal_axes(solid, c, &spread), spread);
  // one segment, centred on the centre of mass: a single segment keeps R (the mean surface distance to the
  // skeleton) large, so delta_theta = delta_d / R stays fine enough for 3 x 3 x 3 neighbourhoods; its length is a
  // whole number (at least 2) of delta_d steps, so that the middle position sits at the centre of mass
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d e = axes.col(k);
    const auto [lo, hi] = span_along(solid, c, e);
    for (int steps = 2 * static_cast<int>(std::floor(0.9 * std::min(-lo, hi) / delta_d)); steps >= 2; steps -= 2) {
      const double half = 0.5 * steps * delta_d * (1 + 1e-9);  // just over, so floor(L / delta_d) counts every step
      const Eigen::Vector3d a = c - half * e, b = c + half * e;
      if (!is_inside(solid, a) || !is_inside(solid, b)) continue;
      core::Skeleton s;
      s.nodes = {a, b};
      s.segments = {{0, 1}};
      return s;
    }
  }
  return {};
}

}  // namespace pinch::geom
