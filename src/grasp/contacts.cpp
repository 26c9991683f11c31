// Band contacts at the extrema of the clipped cross-section, with exact equal-normal reduction.
#include "pinch/grasp/contacts.h"

#include "pinch/geom/convex_hull_2d.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cmath>
#include <limits>

namespace pinch::grasp {

namespace {
// a linkage hand's pads: at most this many re-clippings, stopping when they move less than this (mm)
constexpr int kPadPathPasses = 4;
constexpr double kPadPathTolerance = 0.05;

struct BandPoint {
  Eigen::Vector2d x;       // plane coordinates
  Eigen::Vector3d normal;  // inward, part frame
};

// the points whose normal equals point i's (to 1e-9 in the dot product) among those not yet used, in index order.
// A scan's band has a normal per triangle, thousands in all: past kFewBandPoints the candidates come from i's cell
// of a grid of normals, and from a neighbouring cell only where i's normal lies within kEqualNormalGap of its side
// (equal normals differ by less than that), not from all.
constexpr std::size_t kFewBandPoints = 64;
constexpr double kNormalCell = 1e-3;
constexpr double kEqualNormal = 1.0 - 1e-9;
constexpr double kEqualNormalGap = 5e-5;  // > sqrt(2 (1 - kEqualNormal))

class NormalGroups {
 public:
  using Cell = std::array<std::int64_t, 3>;
  explicit NormalGroups(const std::vector<BandPoint>& pts) : pts_(pts), used_(pts.size(), 0) {
    if (pts.size() <= kFewBandPoints) return;
    cells_.reserve(pts.size());
    for (std::size_t i = 0; i < pts.size(); ++i) cells_.push_back(key(cell(pts[i].normal, Eigen::Vector3d::Zero())) << kIndexBits | i);
    std::sort(cells_.begin(), cells_.end());
    at_.resize(pts.size());
    for (std::size_t r = 0; r < cells_.size(); ++r) at_[cells_[r] & kIndexMask] = static_cast<std::uint32_t>(r);
  }
  bool used(std::size_t i) const { return used_[i]; }
  const std::vector<Eigen::Vector2d>& take(std::size_t i) {
    members_.clear();
    const auto consider = [&](std::size_t j) {
      if (j >= i && !used_[j] && pts_[j].normal.dot(pts_[i].normal) > kEqualNormal) members_.push_back(j);
    };
    if (cells_.empty()) {
      for (std::size_t j = i; j < pts_.size(); ++j) consider(j);
    } else {
      const Eigen::Vector3d& n = pts_[i].normal;
      const Cell c = cell(n, Eigen::Vector3d::Zero());
      // per axis: this cell, and a neighbour only where a matching normal could lie across the side
      std::array<std::array<int, 3>, 3> steps{};  // per axis: 0, then any neighbours
      std::array<int, 3> count{};
      for (int k = 0; k < 3; ++k) {
        steps[k][count[k]++] = 0;
        if (cell(n, -kEqualNormalGap * Eigen::Vector3d::Unit(k))[k] < c[k]) steps[k][count[k]++] = -1;
        if (cell(n, kEqualNormalGap * Eigen::Vector3d::Unit(k))[k] > c[k]) steps[k][count[k]++] = 1;
      }
      for (int x = 0; x < count[0]; ++x)
        for (int y = 0; y < count[1]; ++y)
          for (int z = 0; z < count[2]; ++z)
            if (x || y || z) visit({c[0] + steps[0][x], c[1] + steps[1][y], c[2] + steps[2][z]}, consider);
      // i's own cell from i on, where the sort put it: the earlier indices are not considered
      const std::uint64_t own = cells_[at_[i]] >> kIndexBits;
      for (std::size_t r = at_[i]; r < cells_.size() && (cells_[r] >> kIndexBits) == own; ++r) consider(cells_[r] & kIndexMask);
      std::sort(members_.begin(), members_.end());
    }
    group_.clear();
    for (std::size_t j : members_) used_[j] = 1, group_.push_back(pts_[j].x);
    return group_;
  }

 private:
  // a cell and a point's index in one integer, so that the grid is a sort of plain integers: 11 bits per axis
  // (a unit normal's cells lie in [-1001, 1000]; anything else, a non-unit or NaN normal, shares one cell, and
  // the dot product test decides), then the index
  static constexpr int kIndexBits = 31;
  static constexpr std::uint64_t kIndexMask = (std::uint64_t{1} << kIndexBits) - 1;
  static constexpr std::int64_t kCellBias = 1024, kCellSpan = 2048;
  static Cell cell(const Eigen::Vector3d& n, const Eigen::Vector3d& offset) {
    Cell c;
    for (int k = 0; k < 3; ++k) {
      const double v = std::floor((n[k] + offset[k]) / kNormalCell);
      c[k] = v >= -kCellBias && v < kCellSpan - kCellBias ? static_cast<std::int64_t>(v) : -kCellBias;
    }
    return c;
  }
  static std::uint64_t key(const Cell& c) {
    std::uint64_t k = 0;
    for (int a = 0; a < 3; ++a) k = k << 11 | static_cast<std::uint64_t>(std::clamp<std::int64_t>(c[a] + kCellBias, 0, kCellSpan - 1));
    return k;
  }
  template <class F> void visit(const Cell& c, const F& f) const {
    const std::uint64_t k = key(c);
    for (auto it = std::lower_bound(cells_.begin(), cells_.end(), k << kIndexBits); it != cells_.end() && (*it >> kIndexBits) == k; ++it)
      f(static_cast<std::size_t>(*it & kIndexMask));
  }
  const std::vector<BandPoint>& pts_;
  std::vector<char> used_;
  std::vector<std::uint64_t> cells_;  // sorted: cell, then index
  std::vector<std::uint32_t> at_;     // per point: where it is in cells_
  std::vector<std::size_t> members_;
  std::vector<Eigen::Vector2d> group_;
};

void emit_reduced(const std::vector<BandPoint>& pts, const Eigen::Isometry3d& pose, std::uint8_t finger,
                  std::vector<core::Contact>& out) {
  NormalGroups groups(pts);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (groups.used(i)) continue;
    for (const auto& x : geom::convex_hull_2d(groups.take(i)))
      out.push_back({pose * Eigen::Vector3d(x.x(), 0.0, x.y()), pts[i].normal, finger});
  }
}
}  // namespace

core::GraspStatus find_contacts(const std::vector<geom::SectionSegment>& section, const core::Mesh& mesh,
                                const Eigen::Isometry3d& pose, const core::GraspRegion& region, double epsilon,
                                std::vector<core::Contact>& out) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  constexpr double kTol = 1e-9;
  struct Piece { Eigen::Vector2d a, b; int triangle; };
  std::vector<Piece> inside;
  bool too_wide = false;
  double x_lo = kInf, x_hi = -kInf;
  // Psi_g clipped out of the section; a linkage hand's pads sit deeper once closed on the section's width, so its
  // region follows them: clip again where the pads are at that width until they stop moving
  const auto clip = [&](double shift) {
    inside.clear();
    too_wide = false;
    x_lo = kInf, x_hi = -kInf;
    const double z_min = region.z_min + shift, z_max = region.z_max + shift;
    for (const auto& s : section) {
      Eigen::Vector2d a = s.a, b = s.b;
      if (!geom::clip_to_box(a, b, -kInf, kInf, z_min, z_max)) continue;
      if (std::min(a.x(), b.x()) < region.x_min - kTol || std::max(a.x(), b.x()) > region.x_max + kTol) too_wide = true;
      if (!geom::clip_to_box(a, b, region.x_min, region.x_max, z_min, z_max)) continue;
      inside.push_back({a, b, s.triangle});
      x_lo = std::min({x_lo, a.x(), b.x()});
      x_hi = std::max({x_hi, a.x(), b.x()});
    }
  };
  double shift = core::pad_shift(region, region.x_max - region.x_min);
  clip(shift);
  for (int pass = 0; region.pad_path && pass < kPadPathPasses && !too_wide && !inside.empty(); ++pass) {
    const double next = core::pad_shift(region, x_hi - x_lo);
    if (std::abs(next - shift) < kPadPathTolerance) break;
    clip(shift = next);
  }
  if (too_wide) return core::GraspStatus::kTooWide;
  if (inside.empty()) return core::GraspStatus::kEmpty;

  const Eigen::Vector3d pinch = pose.linear().col(0);
  std::vector<BandPoint> band[2];
  for (const auto& p : inside) {
    const Eigen::Vector3d inward = -core::face_normal(mesh, p.triangle);
    const double facing = inward.dot(pinch);
    for (int finger = 0; finger < 2; ++finger) {
      if (finger == 0 ? !(facing > kTol) : !(facing < -kTol)) continue;
      Eigen::Vector2d a = p.a, b = p.b;
      const double x0 = finger == 0 ? x_lo : x_hi - epsilon, x1 = finger == 0 ? x_lo + epsilon : x_hi;
      if (!geom::clip_to_box(a, b, x0, x1, -kInf, kInf)) continue;
      band[finger].push_back({a, inward});
      band[finger].push_back({b, inward});
    }
  }
  if (band[0].empty() || band[1].empty()) return core::GraspStatus::kOneSided;
  emit_reduced(band[0], pose, 1, out);
  emit_reduced(band[1], pose, 2, out);
  return core::GraspStatus::kContacts;
}

core::GraspStatus contacts_at(const geom::TriangleIndex& triangles, const core::GripperSpec& gripper, const Eigen::Isometry3d& pose,
                              double epsilon, std::vector<geom::SectionSegment>& section, std::vector<core::Contact>& out) {
  section.clear();
  out.clear();
  thread_local std::vector<int> cut;
  const core::GraspRegion region = core::grasp_region(gripper);
  const Eigen::Vector3d& o = pose.translation();
  const double radius = core::grasp_region_radius(gripper) + 1e-6;
  // find_contacts reads only the section's segments within Psi_g's z band (where the pads are); a linkage hand's
  // band moves with its pads, so it keeps the whole ball
  if (region.pad_path) triangles.near_crossing(o, radius, o, pose.linear().col(1), cut);
  else triangles.near_crossing(o, radius, o, pose.linear().col(1), {o, pose.linear().col(2), region.z_min, region.z_max}, cut);
  geom::slice_plane(triangles.mesh(), cut, pose, section);
  return find_contacts(section, triangles.mesh(), pose, region, epsilon, out);
}

}  // namespace pinch::grasp
