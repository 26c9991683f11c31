// Median-split triangle clusters and their conservative ball and plane tests.
#include "pinch/geom/triangle_index.h"

#include "pinch/geom/cross_section.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cmath>
#include <numeric>

namespace pinch::geom {

namespace {

// Splits order[begin, end) at the median of the centroids along their widest axis until kClusterSize or fewer
// are left: compact clusters, where a run of a space-filling curve would now and then jump across the part.
void split(std::vector<int>& order, int begin, int end, const std::vector<TriangleBall>& ball, int leaf) {
  if (end - begin <= leaf) return;
  Eigen::Vector3d lo = ball[order[begin]].c, hi = lo;
  for (int i = begin; i < end; ++i) lo = lo.cwiseMin(ball[order[i]].c), hi = hi.cwiseMax(ball[order[i]].c);
  int axis;
  (hi - lo).maxCoeff(&axis);
  // a median that is a multiple of the leaf size: every cluster but the last is full
  const int mid = begin + ((end - begin) / 2 + leaf - 1) / leaf * leaf;
  std::nth_element(order.begin() + begin, order.begin() + mid, order.begin() + end, [&](int a, int b) {
    return ball[a].c[axis] != ball[b].c[axis] ? ball[a].c[axis] < ball[b].c[axis] : a < b;
  });
  split(order, begin, mid, ball, leaf);
  split(order, mid, end, ball, leaf);
}

// Rounding in the distances compared is some 1e-16 of them: a relative slack far above it keeps every test
// conservative, and far below any gap that matters.
constexpr double kSlack = 1e-9;

// Every corner lies within the ball's radius of its centre: past it the plane leaves them all strictly on one side.
bool may_cut(const Eigen::Vector4d& ball, const Eigen::Vector3d& origin, const Eigen::Vector3d& normal) {
  const Eigen::Vector3d offset = ball.head<3>() - origin;
  return std::abs(offset.dot(normal)) <= ball[3] + kSlack * (offset.norm() + ball[3]);
}

// The same conservative test for the slab: the ball's extent along the axis overlaps [lo, hi].
bool may_meet(const Eigen::Vector4d& ball, const TriangleIndex::Slab& slab) {
  const Eigen::Vector3d offset = ball.head<3>() - slab.origin;
  const double t = offset.dot(slab.axis), slack = kSlack * (offset.norm() + ball[3] + std::max(std::abs(slab.lo), std::abs(slab.hi)));
  return t + ball[3] + slack >= slab.lo && t - ball[3] - slack <= slab.hi;
}

}  // namespace

TriangleIndex::TriangleIndex(const core::Mesh& mesh) : mesh_(&mesh) {
  const int n = static_cast<int>(mesh.triangles.size());
  std::vector<TriangleBall> ball(n);
  for (int t = 0; t < n; ++t) ball[t] = triangle_ball(mesh, t);
  order_.resize(n);
  std::iota(order_.begin(), order_.end(), 0);
  split(order_, 0, n, ball, kClusterSize);
  for (int begin = 0; begin < n; begin += kClusterSize) {
    const int end = std::min(n, begin + kClusterSize);
    core::Bounds box;
    for (int i = begin; i < end; ++i)
      for (int k = 0; k < 3; ++k) {
        const Eigen::Vector3d& v = mesh.vertices[mesh.triangles[order_[i]][k]];
        box.min = box.min.cwiseMin(v), box.max = box.max.cwiseMax(v);
      }
    const Eigen::Vector3d centre = 0.5 * (box.min + box.max);
    double corner = 0.0, reach = 0.0;
    for (int i = begin; i < end; ++i) {
      const TriangleBall& tb = ball[order_[i]];
      reach = std::max(reach, (tb.c - centre).norm() + tb.r);
      for (int k = 0; k < 3; ++k) corner = std::max(corner, (mesh.vertices[mesh.triangles[order_[i]][k]] - centre).norm());
    }
    balls_.emplace_back(centre.x(), centre.y(), centre.z(), corner * (1 + kSlack));
    reach_.push_back(reach * (1 + kSlack));
  }
  for (std::size_t begin = 0; begin < balls_.size(); begin += kGroupSize) {
    const std::size_t end = std::min(balls_.size(), begin + kGroupSize);
    Eigen::AlignedBox3d box;
    for (std::size_t c = begin; c < end; ++c) box.extend(Eigen::Vector3d(balls_[c].head<3>()));
    const Eigen::Vector3d centre = box.center();
    double radius = 0.0, reach = 0.0;
    for (std::size_t c = begin; c < end; ++c) {
      const double away = (balls_[c].head<3>() - centre).norm();
      radius = std::max(radius, away + balls_[c][3]);
      reach = std::max(reach, away + reach_[c]);
    }
    group_balls_.emplace_back(centre.x(), centre.y(), centre.z(), radius * (1 + kSlack));
    group_reach_.push_back(reach * (1 + kSlack));
  }
}

template <class Also, class Keep>
void TriangleIndex::visit(const Eigen::Vector3d& centre, double radius, Also&& also, Keep&& keep) const {
  const int n = static_cast<int>(order_.size());
  for (std::size_t g = 0; g < group_balls_.size(); ++g) {
    // a group is skipped only where each of its clusters would be: its ball holds theirs, and twice the slack
    // covers theirs (see may_cut for `also`)
    const double gap = (group_balls_[g].head<3>() - centre).norm();
    if (gap - group_reach_[g] > radius + 2 * kSlack * (gap + radius + group_reach_[g]) || !also(group_balls_[g])) continue;
    const std::size_t last = std::min(balls_.size(), (g + 1) * kGroupSize);
    for (std::size_t c = g * kGroupSize; c < last; ++c) visit_cluster(c, centre, radius, n, also, keep);
  }
}

template <class Also, class Keep>
void TriangleIndex::visit_cluster(std::size_t c, const Eigen::Vector3d& centre, double radius, int n, Also& also,
                                  Keep& keep) const {
  const double gap = (balls_[c].head<3>() - centre).norm(), slack = kSlack * (gap + radius + reach_[c]);
  // a triangle of the cluster passes only if gap - |its centroid - cluster centre| <= radius + its r
  if (gap - reach_[c] > radius + slack || !also(balls_[c])) return;
  // and surely passes if gap + |its centroid - cluster centre| <= radius
  const bool inside = gap + reach_[c] + slack <= radius;
  const int begin = static_cast<int>(c) * kClusterSize, end = std::min(n, begin + kClusterSize);
  for (int i = begin; i < end; ++i) {
    if (inside) { keep(c, order_[i]); continue; }
    const TriangleBall tb = triangle_ball(*mesh_, order_[i]);
    if ((tb.c - centre).norm() <= radius + tb.r) keep(c, order_[i]);
  }
}

namespace {
// A set of small integers as bits: marking is O(1), and only the words a query marked are read back, in
// ascending order, and cleared; a query returns its answer sorted without sorting it, and costs nothing per
// triangle of a scan's million that it does not meet.
struct Bits {
  std::vector<std::uint64_t> words;  // all zero between queries
  std::vector<std::size_t> marked;   // the words made non-zero
  void reserve(std::size_t n) {
    if (words.size() < (n + 63) / 64) words.resize((n + 63) / 64, 0);
  }
  void set(std::size_t i) {
    std::uint64_t& w = words[i >> 6];
    if (!w) marked.push_back(i >> 6);
    w |= std::uint64_t{1} << (i & 63);
  }
  template <class F>
  void take(F&& f) {
    std::sort(marked.begin(), marked.end());
    for (std::size_t w : marked) {
      for (std::uint64_t b = words[w]; b; b &= b - 1) f(static_cast<int>(w * 64 + static_cast<std::size_t>(std::countr_zero(b))));
      words[w] = 0;
    }
    marked.clear();
  }
};
}  // namespace

TriangleIndex::Near TriangleIndex::near_clusters(const Eigen::Vector3d& centre, double radius) const {
  Near out;
  thread_local Bits kept;
  thread_local std::vector<int> position;  // of each kept triangle in out.triangles
  kept.reserve(mesh_->triangles.size());
  if (position.size() < mesh_->triangles.size()) position.resize(mesh_->triangles.size());
  std::size_t last = balls_.size();
  visit(centre, radius, [](const Eigen::Vector4d&) { return true; }, [&](std::size_t c, int t) {
    if (c != last) out.balls.push_back(balls_[c]), out.members.emplace_back(), last = c;
    out.members.back().push_back(t);
    kept.set(static_cast<std::size_t>(t));
  });
  kept.take([&](int t) { position[t] = static_cast<int>(out.triangles.size()), out.triangles.push_back(t); });
  for (auto& m : out.members)
    for (int& t : m) t = position[t];
  return out;
}

template <class Also>
void TriangleIndex::kept_in_ball(const Eigen::Vector3d& centre, double radius, Also&& also, std::vector<int>& out) const {
  thread_local Bits kept;
  kept.reserve(mesh_->triangles.size());
  visit(centre, radius, also, [&](std::size_t, int t) { kept.set(static_cast<std::size_t>(t)); });
  out.clear();
  kept.take([&](int t) { out.push_back(t); });
}

void TriangleIndex::near_crossing(const Eigen::Vector3d& centre, double radius, const Eigen::Vector3d& origin,
                                  const Eigen::Vector3d& normal, std::vector<int>& out) const {
  kept_in_ball(centre, radius, [&](const Eigen::Vector4d& ball) { return may_cut(ball, origin, normal); }, out);
}

void TriangleIndex::near_crossing(const Eigen::Vector3d& centre, double radius, const Eigen::Vector3d& origin,
                                  const Eigen::Vector3d& normal, const Slab& slab, std::vector<int>& out) const {
  kept_in_ball(centre, radius, [&](const Eigen::Vector4d& ball) { return may_cut(ball, origin, normal) && may_meet(ball, slab); },
               out);
}

void TriangleIndex::select(const Near& near, const std::function<bool(const Eigen::Vector4d&)>& keep,
                           std::vector<int>& positions) {
  thread_local Bits take;
  take.reserve(near.triangles.size());
  for (std::size_t c = 0; c < near.balls.size(); ++c)
    if (keep(near.balls[c]))
      for (int i : near.members[c]) take.set(static_cast<std::size_t>(i));
  positions.clear();
  take.take([&](int i) { positions.push_back(i); });
}

void TriangleIndex::crossing(const Near& near, const Eigen::Vector3d& origin, const Eigen::Vector3d& normal,
                             std::vector<int>& out) {
  select(near, [&](const Eigen::Vector4d& ball) { return may_cut(ball, origin, normal); }, out);
  for (int& i : out) i = near.triangles[i];
}

}  // namespace pinch::geom
