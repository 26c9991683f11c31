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

namespace pinch::bin_picking {

/// A figure with its two-sided 95 % confidence interval.
struct Estimate {
  double value = 0.0, lo = 0.0, hi = 0.0;
  int n = 0;  ///< observations behind it
};

/// Area under the ROC curve of `score` for telling `success` from failure: the chance that a random success scores
/// above a random failure, ties counting half (Mann-Whitney). CI from DeLong's variance (normal, clipped to
/// [0, 1]). Without a success or without a failure the AUC is undefined: value NaN.
Estimate roc_auc(const std::vector<double>& score, const std::vector<bool>& success);

/// Spearman's rank correlation of x and y (midranks for ties), CI by Fisher's z with the variance 1.06 / (n - 3)
/// (Fieller, Hartley and Pearson). Fewer than 4 pairs, or a constant x or y: value NaN.
Estimate spearman_rho(const std::vector<double>& x, const std::vector<double>& y);

/// Exact McNemar test of paired successes: of the pairs where exactly one side succeeded, a_only had only a succeed
/// and b_only only b; two-sided p from the binomial(a_only + b_only, ½).
double mcnemar_exact_p(int a_only, int b_only);

/// Cohen's κ of two raters' yes/no verdicts on the same items (equal sizes): (p_o - p_e) / (1 - p_e), 1 when both
/// say the same of every item and chance agreement is total.
double cohen_kappa(const std::vector<bool>& a, const std::vector<bool>& b);

/// Wilson's 95 % interval of a share k of n.
Estimate wilson_share(int k, int n);

}  // namespace pinch::bin_picking
