// Segment frames, loop counts and poses of the dense grasp grid.
#include "pinch/grasp/sampling_grid.h"

#include <algorithm>
#include <cmath>

namespace pinch::grasp {

SegmentFrame segment_frame(const core::Skeleton& s, int i) {
  SegmentFrame f;
  const Eigen::Vector3d a = s.nodes[s.segments[i][0]], b = s.nodes[s.segments[i][1]];
  f.origin = a;
  f.length = (b - a).norm();
  f.t = (b - a) / f.length;
  int axis = 0;
  for (int k = 1; k < 3; ++k)
    if (std::abs(f.t[k]) < std::abs(f.t[axis])) axis = k;
  const Eigen::Vector3d e = Eigen::Vector3d::Unit(axis);
  f.u0 = (e - e.dot(f.t) * f.t).normalized();
  f.v0 = f.t.cross(f.u0);
  return f;
}

Eigen::Isometry3d grasp_pose(const SegmentFrame& f, double d, double theta, double phi) {
  const Eigen::Vector3d p = std::cos(theta) * f.u0 + std::sin(theta) * f.v0;
  const Eigen::Vector3d a = std::cos(phi) * f.t.cross(p) + std::sin(phi) * f.t;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear().col(0) = p;
  T.linear().col(1) = a.cross(p);
  T.linear().col(2) = a;
  T.translation() = f.origin + d * f.t;
  return T;
}

int loop_count(double limit, double delta) {
  if (limit < 0.0) return 0;
  return static_cast<int>(std::floor(limit / delta + 1e-9)) + 1;
}

namespace {
void count_samples(const core::Skeleton& s, core::GridShape& g) {
  g.n_theta = loop_count(2.0 * M_PI - g.delta_theta, g.delta_theta);
  g.n_phi = loop_count(M_PI, g.delta_phi);
  g.first.clear(), g.n_d.clear(), g.total = 0;
  for (int i = 0; i < static_cast<int>(s.segments.size()); ++i) {
    g.first.push_back(g.total);
    g.n_d.push_back(loop_count(s.length(i), g.delta_d));
    g.total += static_cast<std::size_t>(g.n_d.back()) * g.n_theta * g.n_phi;
  }
}
}  // namespace

core::GridShape make_grid(const core::Skeleton& s, const core::Params& params, double average_radius) {
  core::GridShape g;
  g.delta_d = params.delta_d;
  g.average_radius = average_radius;
  const double paper_step = std::min(params.delta_d / average_radius, kMostAngleStep);
  g.delta_theta = std::isfinite(params.delta_theta) ? params.delta_theta : paper_step;
  g.delta_phi = std::isfinite(params.delta_phi) ? params.delta_phi : paper_step;
  count_samples(s, g);
  g.paper_total = g.total;
  // the budget widens only steps the paper's rule chose: a user's own steps are taken as given
  const bool derived = !std::isfinite(params.delta_theta) && !std::isfinite(params.delta_phi);
  while (derived && g.total > kSampleBudget && g.n_theta > 1 && g.n_phi > 1) {
    g.delta_theta *= 1.02, g.delta_phi *= 1.02;
    count_samples(s, g);
  }
  return g;
}

}  // namespace pinch::grasp
