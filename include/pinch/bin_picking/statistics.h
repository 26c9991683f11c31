// The paired t-test of Table IV, with p values accurate far into the tail (the paper reports 7.55e-25).
#pragma once
#include <vector>

namespace pinch::bin_picking {

struct PairedTTest {
  double mean_a = 0, sd_a = 0, mean_b = 0, sd_b = 0;  ///< per-set mean and sample standard deviation
  double mean_difference = 0, t = 0;
  int df = 0;
  double p_two_sided = 1.0;
};

/// Two-sided paired t-test of a against b. p = I_{df/(df+t²)}(df/2, 1/2), the regularised incomplete beta function
/// evaluated directly by its continued fraction (modified Lentz), never as 1 - CDF, so tiny p values keep their
/// relative accuracy. All differences equal: t = ±inf and p = 0 (or t = 0, p = 1 when they are all zero).
PairedTTest paired_t_test(const std::vector<double>& a, const std::vector<double>& b);

/// Regularised incomplete beta I_x(a, b), 0 <= x <= 1, a, b > 0.
double incomplete_beta(double x, double a, double b);

}  // namespace pinch::bin_picking
