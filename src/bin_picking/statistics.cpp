// Student's t tail through the regularised incomplete beta function.
#include "pinch/bin_picking/statistics.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace pinch::bin_picking {

namespace {
// continued fraction of I_x(a, b) (converges fast for x < (a + 1) / (a + b + 2)), modified Lentz
double beta_fraction(double x, double a, double b) {
  const double tiny = 1e-300;
  double c = 1.0, d = 1.0 - (a + b) * x / (a + 1.0);
  if (std::abs(d) < tiny) d = tiny;
  d = 1.0 / d;
  double h = d;
  for (int m = 1; m <= 10000; ++m) {
    const double m2 = 2.0 * m;
    double num = m * (b - m) * x / ((a + m2 - 1.0) * (a + m2));
    d = 1.0 + num * d;
    if (std::abs(d) < tiny) d = tiny;
    c = 1.0 + num / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1.0 / d;
    h *= d * c;
    num = -(a + m) * (a + b + m) * x / ((a + m2) * (a + m2 + 1.0));
    d = 1.0 + num * d;
    if (std::abs(d) < tiny) d = tiny;
    c = 1.0 + num / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1.0 / d;
    const double step = d * c;
    h *= step;
    if (std::abs(step - 1.0) < 1e-16) break;
  }
  return h;
}
}  // namespace

double incomplete_beta(double x, double a, double b) {
  if (x <= 0.0) return 0.0;
  if (x >= 1.0) return 1.0;
  const double log_front = std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x);
  if (x < (a + 1.0) / (a + b + 2.0)) return std::exp(log_front) * beta_fraction(x, a, b) / a;
  return 1.0 - std::exp(log_front) * beta_fraction(1.0 - x, b, a) / b;
}

PairedTTest paired_t_test(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size() || a.size() < 2) throw std::invalid_argument("paired t-test needs two samples of equal size >= 2");
  const double n = static_cast<double>(a.size());
  auto mean_sd = [n](const std::vector<double>& v, double& m, double& s) {
    m = 0.0;
    for (double x : v) m += x / n;
    double ss = 0.0;
    for (double x : v) ss += (x - m) * (x - m);
    s = std::sqrt(ss / (n - 1.0));
  };
  PairedTTest r;
  mean_sd(a, r.mean_a, r.sd_a);
  mean_sd(b, r.mean_b, r.sd_b);
  std::vector<double> d(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) d[i] = a[i] - b[i];
  double sd_d = 0.0;
  mean_sd(d, r.mean_difference, sd_d);
  r.df = static_cast<int>(a.size()) - 1;
  if (sd_d == 0.0) {
    r.t = r.mean_difference == 0.0 ? 0.0 : std::copysign(std::numeric_limits<double>::infinity(), r.mean_difference);
    r.p_two_sided = r.mean_difference == 0.0 ? 1.0 : 0.0;
    return r;
  }
  r.t = r.mean_difference / (sd_d / std::sqrt(n));
  r.p_two_sided = incomplete_beta(r.df / (r.df + r.t * r.t), 0.5 * r.df, 0.5);
  return r;
}

}  // namespace pinch::bin_picking
