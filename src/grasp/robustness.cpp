// Neighbourhood statistics on the (d, θ, φ) grid.
#include "pinch/grasp/robustness.h"

#include <algorithm>
#include <cmath>

namespace pinch::grasp {

void score_robustness(const core::GridShape& grid, const std::vector<core::GraspSample>& samples,
                      const std::array<int, 3>& rho, double alpha, core::GraspScores& s) {
  const std::size_t n = samples.size();
  s.r.assign(n, 0.0);
  s.Q.assign(n, 0.0);
  s.flags.resize(n, 0);
  for (auto& f : s.flags) f &= static_cast<std::uint8_t>(~(core::GraspScores::kRobust | core::GraspScores::kSigmaZero));
  const int hd = rho[0] / 2, ht = rho[1] / 2, hp = rho[2] / 2;
  std::vector<double> values;
  std::vector<std::size_t> sigma_zero;
  double r_max_finite = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!(s.q[i] > 0.0)) continue;
    const core::GridIndex g = samples[i].index;
    const int n_d = grid.n_d[g.segment];
    if (g.i_d - hd < 0 || g.i_d + hd >= n_d || g.i_phi - hp < 0 || g.i_phi + hp >= grid.n_phi) continue;
    if (2 * ht + 1 > grid.n_theta) continue;  // the wrapped region would count a sample twice
    values.clear();
    bool robust = true;
    for (int dd = -hd; dd <= hd && robust; ++dd)
      for (int dt = -ht; dt <= ht && robust; ++dt)
        for (int dp = -hp; dp <= hp && robust; ++dp) {
          const int it = ((g.i_theta + dt) % grid.n_theta + grid.n_theta) % grid.n_theta;
          const std::size_t j = grid.flat({g.segment, g.i_d + dd, it, g.i_phi + dp});
          if (!core::is_feasible(samples[j].status) || !(s.q[j] > 0.0)) robust = false;
          else values.push_back(s.q[j]);
        }
    if (!robust) continue;
    s.flags[i] |= core::GraspScores::kRobust;
    double mean = 0.0;
    for (double v : values) mean += v;
    mean /= values.size();
    double ss = 0.0;
    for (double v : values) ss += (v - mean) * (v - mean);
    const double sigma = values.size() > 1 ? std::sqrt(ss / (values.size() - 1)) : 0.0;
    if (sigma > 0.0) {
      s.r[i] = 1.0 / sigma;
      r_max_finite = std::max(r_max_finite, s.r[i]);
    } else {
      sigma_zero.push_back(i);
    }
  }
  for (std::size_t i : sigma_zero) {
    s.r[i] = r_max_finite > 0.0 ? r_max_finite : 1.0;
    s.flags[i] |= core::GraspScores::kSigmaZero;
  }
  double q_max = 0.0, r_max = 0.0;
  for (std::size_t i = 0; i < n; ++i)
    if (s.flags[i] & core::GraspScores::kRobust) {
      q_max = std::max(q_max, s.q[i]);
      r_max = std::max(r_max, s.r[i]);
    }
  for (std::size_t i = 0; i < n; ++i)
    if (s.flags[i] & core::GraspScores::kRobust) s.Q[i] = std::pow(s.q[i] / q_max, alpha) * (s.r[i] / r_max);
}

}  // namespace pinch::grasp
