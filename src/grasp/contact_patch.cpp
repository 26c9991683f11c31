// The pads' contact patches on a grid over each pad's face, and their torsion and tilt radii (contact_patch.h).
#include "pinch/grasp/contact_patch.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>

#include "pinch/core/parallel.h"
#include "pinch/grasp/load_resistance.h"

namespace pinch::grasp {

namespace {

constexpr int kN = kPatchCells;
constexpr double kNone = -std::numeric_limits<double>::infinity();
constexpr int kTiltDirections = 16;  // the least reach is taken over these many directions

// A pad's face: cell (i, j) has its centre at (y0 + (i + ½)hy, z0 + (j + ½)hz), gripper frame.
struct PadGrid {
  double y0, z0, hy, hz, per_hy = 1.0 / hy, per_hz = 1.0 / hz;
  Eigen::Vector2d centre(int i, int j) const { return {y0 + (i + 0.5) * hy, z0 + (j + 0.5) * hz}; }
};

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

// The cells [first, last] whose centres lie in [lo, hi] along an axis of n cells of size 1/per from `origin`, without
// the library's floor and ceil (calls on the baseline x86-64 target, and this runs per column of every triangle).
std::pair<int, int> cell_span(double lo, double hi, double origin, double per) {
  const double a = (lo - origin) * per - 0.5, b = (hi - origin) * per - 0.5;
  if (b < 0.0 || a > kN - 1) return {1, 0};
  const int first = a <= 0.0 ? 0 : int(a) + (double(int(a)) < a);
  const int last = b >= kN - 1 ? kN - 1 : int(b);
  return {first, last};
}

// How far out towards pad k the triangle (gripper frame) lies over the cell centres it covers (kSign[k]·x: -x for
// finger 1, +x for finger 2), the largest per cell kept in `out` and over all cells in `top`. Column by column:
// where the column's line crosses the triangle, then the plane's x at each cell centre in that stretch.
constexpr std::array<double, 2> kSign{-1.0, 1.0};
void rasterise(const std::array<Eigen::Vector3d, 3>& p, const PadGrid& g, int k, std::vector<double>& out, double& top) {
  const double sign = kSign[k];
  std::array<Eigen::Vector2d, 3> q;
  for (int v = 0; v < 3; ++v) q[v] = {p[v].y(), p[v].z()};
  const double area = cross(q[1] - q[0], q[2] - q[0]);
  if (std::abs(area) < 1e-12) return;  // edge-on to the pads: its neighbours carry the surface
  // x = x0 + gy (y - y0) + gz (z - z0) over the triangle's plane
  const double gy = ((p[1].x() - p[0].x()) * (q[2] - q[0]).y() - (p[2].x() - p[0].x()) * (q[1] - q[0]).y()) / area;
  const double gz = ((p[2].x() - p[0].x()) * (q[1] - q[0]).x() - (p[1].x() - p[0].x()) * (q[2] - q[0]).x()) / area;
  const double ylo = std::min({q[0].x(), q[1].x(), q[2].x()}), yhi = std::max({q[0].x(), q[1].x(), q[2].x()});
  const auto [i0, i1] = cell_span(ylo, yhi, g.y0, g.per_hy);
  // each edge as z = z_a + slope (y - y_a) over [y_a, y_b]; an edge along z spans its two ends where y is its own
  struct Edge { double y_a, y_b, z_a, z_b, slope; };
  std::array<Edge, 3> edges;
  for (int e = 0; e < 3; ++e) {
    Eigen::Vector2d a = q[e], b = q[(e + 1) % 3];
    if (a.x() > b.x()) std::swap(a, b);
    edges[e] = {a.x(), b.x(), a.y(), b.y(), b.x() > a.x() ? (b.y() - a.y()) / (b.x() - a.x()) : 0.0};
  }
  for (int i = i0; i <= i1; ++i) {
    const double y = g.y0 + (i + 0.5) * g.hy;
    double zlo = std::numeric_limits<double>::infinity(), zhi = -zlo;
    for (const Edge& e : edges) {
      if (y < e.y_a || y > e.y_b) continue;
      const double z = e.y_b > e.y_a ? e.z_a + e.slope * (y - e.y_a) : e.z_a, z2 = e.y_b > e.y_a ? z : e.z_b;
      zlo = std::min(zlo, std::min(z, z2)), zhi = std::max(zhi, std::max(z, z2));
    }
    const auto [j0, j1] = cell_span(zlo, zhi, g.z0, g.per_hz);
    const double x_row = p[0].x() + gy * (y - q[0].x()) + gz * (g.z0 + 0.5 * g.hz - q[0].y()), step = gz * g.hz;
    for (int j = j0; j <= j1; ++j) {
      const double h = sign * (x_row + step * j);
      out[i * kN + j] = std::max(out[i * kN + j], h);
      top = std::max(top, h);
    }
  }
}

// The patch of one pad from how far out the part lies over each cell: the cells within ε of the farthest.
core::PadPatch summarise(const std::vector<double>& h, const PadGrid& g, double epsilon) {
  const double top = *std::max_element(h.begin(), h.end());
  std::vector<Eigen::Vector2d> cells, rims;  // rims: each column's first and last cell, whose hull is the patch's
  for (int i = 0; i < kN; ++i) {
    const std::size_t before = cells.size();
    for (int j = 0; j < kN; ++j)
      if (top != kNone && h[i * kN + j] >= top - epsilon) cells.push_back(g.centre(i, j));
    if (cells.size() > before) rims.push_back(cells[before]), rims.push_back(cells.back());
  }
  if (cells.empty()) cells.push_back(g.centre(kN / 2, kN / 2)), rims.push_back(cells[0]);
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  for (const auto& c : cells) centroid += c / double(cells.size());
  // a cell's own mean distance from a point r away, close to sqrt(r² + its second moment) at every r
  const double cell_moment = (g.hy * g.hy + g.hz * g.hz) / 12.0;
  double torsion = 0.0, tilt = std::numeric_limits<double>::infinity();
  for (const auto& c : cells) torsion += std::sqrt((c - centroid).squaredNorm() + cell_moment) / double(cells.size());
  for (int k = 0; k < kTiltDirections; ++k) {
    const Eigen::Vector2d u(std::cos(2.0 * M_PI * k / kTiltDirections), std::sin(2.0 * M_PI * k / kTiltDirections));
    double reach = 0.0;
    for (const auto& c : rims) reach = std::max(reach, (c - centroid).dot(u) + 0.5 * (g.hy * std::abs(u.x()) + g.hz * std::abs(u.y())));
    tilt = std::min(tilt, reach);
  }
  return {double(cells.size()) * g.hy * g.hz, torsion, tilt};
}

}  // namespace

core::PadPatch disc_patch(double a) { return {M_PI * a * a, (2.0 / 3.0) * a, a}; }

double pad_reach(const core::GripperSpec& gripper) {
  return std::hypot(core::grasp_region_radius(gripper), 0.5 * gripper.finger_width);
}

PatchCandidates patch_candidates(const core::Mesh& mesh, const std::vector<int>& near) {
  PatchCandidates out{&mesh, {}};
  out.clusters.triangles = near;
  return out;
}

PatchCandidates patch_candidates(const core::Mesh& mesh, geom::TriangleIndex::Near near) { return {&mesh, std::move(near)}; }

std::array<core::PadPatch, 2> pad_patches(const PatchCandidates& candidates, const Eigen::Isometry3d& pose,
                                          const core::GripperSpec& gripper, double gap, double epsilon) {
  const core::GraspRegion region = core::grasp_region(gripper);
  const double shift = core::pad_shift(region, gap);
  const PadGrid g{-0.5 * gripper.finger_width, region.z_min + shift, gripper.finger_width / kN, (region.z_max - region.z_min) / kN};
  std::array<std::vector<double>, 2> h{std::vector<double>(kN * kN, kNone), std::vector<double>(kN * kN, kNone)};
  std::array<double, 2> top{kNone, kNone};
  const Eigen::Isometry3d gripper_T_part = pose.inverse();
  const Eigen::Matrix3d R = gripper_T_part.linear();
  const Eigen::Vector3d o = gripper_T_part.translation();
  const double y_lo = g.y0, y_hi = g.y0 + kN * g.hy, z_lo = g.z0, z_hi = g.z0 + kN * g.hz;
  // most triangles near the grasp point miss the pads' faces: by their clusters' balls, then their corners
  const auto misses = [&](const Eigen::Vector4d& s, double slack) {
    const double yc = R.row(1).dot(s.head<3>()) + o.y(), zc = R.row(2).dot(s.head<3>()) + o.z(), w = s.w() + slack;
    return yc + w < y_lo || yc - w > y_hi || zc + w < z_lo || zc - w > z_hi;
  };
  thread_local std::vector<int> order;
  const geom::TriangleIndex::Near& near = candidates.clusters;
  if (near.balls.empty()) {
    order.resize(near.triangles.size());
    std::iota(order.begin(), order.end(), 0);
  } else {
    // a cluster ball holds all its corners: missing the faces by more than rounding, all of them miss
    const double slack = 1e-9 * (1.0 + o.norm() + std::abs(y_lo) + std::abs(y_hi) + std::abs(z_lo) + std::abs(z_hi));
    geom::TriangleIndex::select(near, [&](const Eigen::Vector4d& b) { return !misses(b, b.w() * 1e-9 + slack); }, order);
  }
  const core::Mesh& mesh = *candidates.mesh;
  for (int position : order) {
    const int t = near.triangles[position];
    std::array<Eigen::Vector3d, 3> p;
    for (int k = 0; k < 3; ++k) p[k] = gripper_T_part * mesh.vertices[mesh.triangles[t][k]];
    if (std::max({p[0].y(), p[1].y(), p[2].y()}) < y_lo || std::min({p[0].y(), p[1].y(), p[2].y()}) > y_hi) continue;
    if (std::max({p[0].z(), p[1].z(), p[2].z()}) < z_lo || std::min({p[0].z(), p[1].z(), p[2].z()}) > z_hi) continue;
    // a triangle lying wholly more than ε behind what a pad has met so far cannot change its patch: not drawn for it
    for (int k = 0; k < 2; ++k)
      if (std::max({kSign[k] * p[0].x(), kSign[k] * p[1].x(), kSign[k] * p[2].x()}) >= top[k] - epsilon) rasterise(p, g, k, h[k], top[k]);
  }
  return {summarise(h[0], g, epsilon), summarise(h[1], g, epsilon)};
}

std::array<core::PadPatch, 2> pad_patches(const core::Mesh& mesh, const std::vector<int>& near, const Eigen::Isometry3d& pose,
                                          const core::GripperSpec& gripper, double gap, double epsilon) {
  return pad_patches(patch_candidates(mesh, near), pose, gripper, gap, epsilon);
}

std::vector<double> lambda_patch(const geom::Part& part, const core::GripperSpec& gripper, const core::Params& params,
                                 const core::GraspSet& set, int threads) {
  const LoadModel model = load_model(set, params);
  const double reach = pad_reach(gripper) + 1e-6;
  std::vector<double> out(set.samples.size(), 0.0);
  // the samples of one skeleton position share its point, so its triangles are gathered once (the scan through the
  // whole mesh is what a grasp would cost otherwise)
  std::map<std::pair<int, int>, std::vector<std::size_t>> by_position;
  for (std::size_t i = 0; i < set.samples.size(); ++i)
    if ((set.scores.flags[i] & core::GraspScores::kRobust) && set.samples[i].status == core::GraspStatus::kContacts)
      by_position[{set.samples[i].index.segment, set.samples[i].index.i_d}].push_back(i);
  std::vector<const std::vector<std::size_t>*> positions;
  for (const auto& [position, samples] : by_position) positions.push_back(&samples);
  const geom::TriangleIndex triangles(part.mesh);
  std::atomic<std::size_t> next{0};
  core::run_workers(threads, positions.size(), [&] {
    for (std::size_t w; (w = next++) < positions.size();) {
      const std::vector<std::size_t>& samples = *positions[w];
      const PatchCandidates near =
          patch_candidates(part.mesh, triangles.near_clusters(set.samples[samples.front()].pose.translation(), reach));
      for (std::size_t i : samples) {
        const core::GraspSample& g = set.samples[i];
        const core::Contact* contacts = set.contacts.data() + g.contact_begin;
        const auto pads = pad_patches(near, g.pose, gripper, contact_gap(contacts, g.contact_count, g.pose), params.epsilon);
        out[i] = load_resistance(contacts, g.contact_count, g.pose, pads, straight_down_gravity(g.pose), model).lambda;
      }
    }
  });
  return out;
}

double contact_gap(const core::Contact* contacts, std::size_t count, const Eigen::Isometry3d& pose) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  const Eigen::Isometry3d gripper_T_part = pose.inverse();
  for (std::size_t i = 0; i < count; ++i) {
    const double x = (gripper_T_part * contacts[i].point).x();
    lo = std::min(lo, x), hi = std::max(hi, x);
  }
  return count > 0 ? hi - lo : 0.0;
}

}  // namespace pinch::grasp
