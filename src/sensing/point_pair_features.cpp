// Point-pair-feature voting: the model's hash table, the scene's votes and the clustering of their peaks.
#include "point_pair_features.h"

#include "pinch/core/parallel.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <unordered_map>

namespace pinch::sensing {

namespace {

// the rigid motion taking p to the origin and n onto +x
Eigen::Isometry3d to_local(const Eigen::Vector3d& p, const Eigen::Vector3d& n) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::Quaterniond::FromTwoVectors(n, Eigen::Vector3d::UnitX()).toRotationMatrix();
  T.translation() = -(T.linear() * p);
  return T;
}

// the angle of q about +x once (p, n) is taken to the origin and +x
double alpha_of(const Eigen::Isometry3d& local, const Eigen::Vector3d& q) {
  const Eigen::Vector3d v = local * q;
  return std::atan2(v.z(), v.y());
}

// between unit n and any d (quantised in steps far coarser than acos's loss near 0 and π)
double angle(const Eigen::Vector3d& n, const Eigen::Vector3d& d, double d_norm) {
  return std::acos(std::clamp(n.dot(d) / d_norm, -1.0, 1.0));
}

}  // namespace

// a uniform grid over the live points, for the pairs within max_distance of a reference
struct PointPairModel::Grid {
  double cell;
  std::unordered_map<std::uint64_t, std::vector<int>> cells;
  static std::uint64_t pack(long x, long y, long z) {
    return (std::uint64_t(x + (1 << 20)) << 42) | (std::uint64_t(y + (1 << 20)) << 21) | std::uint64_t(z + (1 << 20));
  }
  long at(double v) const { return static_cast<long>(std::floor(v / cell)); }
  Grid(const OrientedPoints& s, const std::vector<int>& live, double c) : cell(c) {
    for (int i : live) cells[pack(at(s.points[i].x()), at(s.points[i].y()), at(s.points[i].z()))].push_back(i);
  }
  template <class F>
  void near(const Eigen::Vector3d& p, F f) const {
    const long x = at(p.x()), y = at(p.y()), z = at(p.z());
    for (long i = x - 1; i <= x + 1; ++i)
      for (long j = y - 1; j <= y + 1; ++j)
        for (long k = z - 1; k <= z + 1; ++k)
          if (auto it = cells.find(pack(i, j, k)); it != cells.end())
            for (int q : it->second) f(q);
  }
};


std::uint64_t PointPairModel::key(const Eigen::Vector3d& p1, const Eigen::Vector3d& n1, const Eigen::Vector3d& p2,
                                  const Eigen::Vector3d& n2) const {
  const Eigen::Vector3d d = p2 - p1;
  const double dist = std::max(1e-12, d.norm());
  const auto q = [&](double a) { return std::uint64_t(std::min(255.0, std::floor(a / angle_step_))); };
  return (std::uint64_t(std::floor(dist / distance_step_)) << 24) | (q(angle(n1, d, dist)) << 16) | (q(angle(n2, d, dist)) << 8) |
         q(angle(n1, n2, 1.0));
}

PointPairModel::PointPairModel(OrientedPoints model, double distance_step, double angle_step, double max_distance)
    : model_(std::move(model)), distance_step_(distance_step), angle_step_(angle_step), max_distance_(max_distance),
      alpha_bins_(static_cast<int>(std::ceil(2 * M_PI / angle_step))) {
  const int n = size();
  for (int r = 0; r < n; ++r) {
    const Eigen::Isometry3d local = to_local(model_.points[r], model_.normals[r]);
    for (int i = 0; i < n; ++i) {
      if (i == r || (model_.points[i] - model_.points[r]).norm() > max_distance_) continue;
      table_.push_back({key(model_.points[r], model_.normals[r], model_.points[i], model_.normals[i]), r,
                        static_cast<float>(alpha_of(local, model_.points[i]))});
    }
  }
  std::stable_sort(table_.begin(), table_.end(), [](const Entry& a, const Entry& b) { return a.key < b.key; });
  max_bucket_ = std::max<std::size_t>(64, table_.size() / 1000);
  for (std::size_t i = 0; i < table_.size();) {
    std::size_t j = i;
    while (j < table_.size() && table_[j].key == table_[i].key) ++j;
    buckets_[table_[i].key] = {i, j};
    i = j;
  }
}

PoseHypothesis PointPairModel::peak(const OrientedPoints& scene, const Grid& grid, int r, std::vector<int>& votes,
                                    std::vector<int>& touched) const {
  const Eigen::Vector3d& sp = scene.points[r];
  const Eigen::Vector3d& sn = scene.normals[r];
  const Eigen::Isometry3d local = to_local(sp, sn);
  grid.near(sp, [&](int i) {
    if (i == r || (i & 1) || (scene.points[i] - sp).norm() > max_distance_) return;  // every other point pairs
    const std::uint64_t kk = key(sp, sn, scene.points[i], scene.normals[i]);
    const auto bucket = buckets_.find(kk);
    if (bucket == buckets_.end()) return;
    auto lo = table_.begin() + bucket->second.first, hi = table_.begin() + bucket->second.second;
    if (static_cast<std::size_t>(hi - lo) > max_bucket_) return;
    const double alpha_s = alpha_of(local, scene.points[i]);
    for (; lo != hi; ++lo) {
      double a = alpha_s - lo->alpha;
      a -= 2 * M_PI * std::floor(a / (2 * M_PI));
      const std::size_t cell = static_cast<std::size_t>(lo->reference) * alpha_bins_ + std::min(alpha_bins_ - 1, int(a / angle_step_));
      if (votes[cell]++ == 0) touched.push_back(static_cast<int>(cell));
    }
  });
  int best = -1;
  for (int c : touched)
    if (best < 0 || votes[c] > votes[best] || (votes[c] == votes[best] && c < best)) best = c;
  PoseHypothesis h;
  if (best >= 0) {
    const int m = best / alpha_bins_;
    const double a = (best % alpha_bins_ + 0.5) * angle_step_;
    h = {local.inverse() * Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()) * to_local(model_.points[m], model_.normals[m]),
         double(votes[best])};
  }
  for (int c : touched) votes[c] = 0;
  touched.clear();
  return h;
}

std::vector<PoseHypothesis> PointPairModel::match(const OrientedPoints& scene, const std::vector<int>& live, int ref_stride,
                                                  double cluster_mm, int threads) const {
  const Grid grid(scene, live, max_distance_);
  const std::size_t refs = (live.size() + std::max(1, ref_stride) - 1) / std::max(1, ref_stride);
  std::vector<PoseHypothesis> peaks(refs);
  std::atomic<std::size_t> next{0};
  core::run_workers(threads, refs, [&] {
    std::vector<int> votes(static_cast<std::size_t>(size()) * alpha_bins_, 0), touched;
    for (std::size_t k; (k = next++) < refs;) peaks[k] = peak(scene, grid, live[k * std::max(1, ref_stride)], votes, touched);
  });
  peaks.erase(std::remove_if(peaks.begin(), peaks.end(), [](const PoseHypothesis& h) { return h.votes <= 0; }), peaks.end());
  // the peaks, most votes first, gathered into clusters that keep their strongest pose
  std::stable_sort(peaks.begin(), peaks.end(), [](const PoseHypothesis& a, const PoseHypothesis& b) { return a.votes > b.votes; });
  std::vector<PoseHypothesis> clusters;
  for (const PoseHypothesis& p : peaks) {
    bool joined = false;
    for (PoseHypothesis& c : clusters) {
      const double dt = (c.scene_T_model.translation() - p.scene_T_model.translation()).norm();
      const double dr = Eigen::AngleAxisd(c.scene_T_model.linear().transpose() * p.scene_T_model.linear()).angle();
      if (dt < cluster_mm && dr < 2 * angle_step_) {
        c.votes += p.votes, joined = true;
        break;
      }
    }
    if (!joined) clusters.push_back(p);
  }
  std::stable_sort(clusters.begin(), clusters.end(), [](const PoseHypothesis& a, const PoseHypothesis& b) { return a.votes > b.votes; });
  return clusters;
}

}  // namespace pinch::sensing
