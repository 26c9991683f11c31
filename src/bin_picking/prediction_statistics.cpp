// How well a score predicts pick success: ROC AUC (DeLong), Spearman's ρ (Fisher z), McNemar, Wilson, Cohen's κ.
#include <algorithm>
#include <boost/math/distributions/binomial.hpp>
#include <cmath>
#include <limits>
#include <numeric>

#include "pinch/bin_picking/statistics.h"

namespace pinch::bin_picking {

namespace {

constexpr double kZ95 = 1.959963984540054;  // the normal distribution's 97.5 % quantile
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// midranks (1-based), ties sharing the mean of their ranks
std::vector<double> midranks(const std::vector<double>& v) {
  std::vector<std::size_t> order(v.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return v[a] < v[b]; });
  std::vector<double> rank(v.size());
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i;
    while (j + 1 < order.size() && v[order[j + 1]] == v[order[i]]) ++j;
    for (std::size_t k = i; k <= j; ++k) rank[order[k]] = 0.5 * double(i + j) + 1.0;
    i = j + 1;
  }
  return rank;
}

double sample_variance(const std::vector<double>& v) {
  if (v.size() < 2) return 0.0;
  const double mean = std::accumulate(v.begin(), v.end(), 0.0) / double(v.size());
  double s = 0.0;
  for (double x : v) s += (x - mean) * (x - mean);
  return s / double(v.size() - 1);
}

}  // namespace

Estimate roc_auc(const std::vector<double>& score, const std::vector<bool>& success) {
  std::vector<double> pos, neg;
  for (std::size_t i = 0; i < score.size(); ++i) (success[i] ? pos : neg).push_back(score[i]);
  Estimate e;
  e.n = static_cast<int>(score.size());
  if (pos.empty() || neg.empty()) return e.value = e.lo = e.hi = kNaN, e;
  // DeLong's structural components: each success's share of failures it beats, each failure's share of successes
  // that beat it; their variances give the AUC's
  auto psi = [](double p, double n) { return p > n ? 1.0 : p == n ? 0.5 : 0.0; };
  std::vector<double> v10(pos.size(), 0.0), v01(neg.size(), 0.0);
  for (std::size_t i = 0; i < pos.size(); ++i)
    for (std::size_t j = 0; j < neg.size(); ++j) {
      const double s = psi(pos[i], neg[j]);
      v10[i] += s, v01[j] += s;
    }
  for (double& x : v10) x /= double(neg.size());
  for (double& x : v01) x /= double(pos.size());
  e.value = std::accumulate(v10.begin(), v10.end(), 0.0) / double(pos.size());
  const double se = std::sqrt(sample_variance(v10) / double(pos.size()) + sample_variance(v01) / double(neg.size()));
  e.lo = std::max(0.0, e.value - kZ95 * se);
  e.hi = std::min(1.0, e.value + kZ95 * se);
  return e;
}

Estimate spearman_rho(const std::vector<double>& x, const std::vector<double>& y) {
  Estimate e;
  e.n = static_cast<int>(x.size());
  e.value = e.lo = e.hi = kNaN;
  if (x.size() < 4) return e;
  const std::vector<double> rx = midranks(x), ry = midranks(y);
  const double mean = 0.5 * double(x.size() + 1);
  double sxy = 0, sxx = 0, syy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxy += (rx[i] - mean) * (ry[i] - mean);
    sxx += (rx[i] - mean) * (rx[i] - mean);
    syy += (ry[i] - mean) * (ry[i] - mean);
  }
  if (sxx == 0.0 || syy == 0.0) return e;
  e.value = sxy / std::sqrt(sxx * syy);
  const double z = std::atanh(std::clamp(e.value, -0.999999, 0.999999)), se = std::sqrt(1.06 / double(x.size() - 3));
  e.lo = std::tanh(z - kZ95 * se);
  e.hi = std::tanh(z + kZ95 * se);
  return e;
}

double mcnemar_exact_p(int a_only, int b_only) {
  const int n = a_only + b_only;
  if (n == 0) return 1.0;
  const boost::math::binomial_distribution<double> b(n, 0.5);
  return std::min(1.0, 2.0 * boost::math::cdf(b, std::min(a_only, b_only)));
}

Estimate wilson_share(int k, int n) {
  Estimate e;
  e.n = n;
  if (n <= 0) return e.value = e.lo = e.hi = kNaN, e;
  const double p = double(k) / n, z2 = kZ95 * kZ95, d = 1.0 + z2 / n;
  const double centre = (p + z2 / (2.0 * n)) / d, half = kZ95 * std::sqrt(p * (1 - p) / n + z2 / (4.0 * n * n)) / d;
  e.value = p;
  e.lo = std::max(0.0, centre - half);
  e.hi = std::min(1.0, centre + half);
  return e;
}

double cohen_kappa(const std::vector<bool>& a, const std::vector<bool>& b) {
  int agree = 0, a_yes = 0, b_yes = 0;
  for (std::size_t k = 0; k < a.size(); ++k) agree += a[k] == b[k], a_yes += a[k], b_yes += b[k];
  const double n = double(a.size()), p_o = agree / n;
  const double p_e = (a_yes / n) * (b_yes / n) + (1 - a_yes / n) * (1 - b_yes / n);
  return p_e < 1.0 ? (p_o - p_e) / (1.0 - p_e) : 1.0;
}

}  // namespace pinch::bin_picking
