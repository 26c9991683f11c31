// The paired t-test against closed forms: the t CDF for 1 and 2 degrees of freedom, and I_x(a, 1) = x^a deep in
// the tail where 1 - CDF would lose every digit.
#include <gtest/gtest.h>

#include <cmath>

#include "pinch/bin_picking/statistics.h"

using namespace pinch::bin_picking;

TEST(Statistics, IncompleteBetaClosedForms) {
  for (double x : {0.01, 0.3, 0.77})
    for (double a : {0.5, 2.0, 12.0, 40.0}) EXPECT_NEAR(incomplete_beta(x, a, 1.0), std::pow(x, a), 1e-12 * std::pow(x, a));
  EXPECT_NEAR(incomplete_beta(0.01, 12.0, 1.0) / 1e-24, 1.0, 1e-10) << "relative accuracy at 1e-24";
  // I_x(1, b) = 1 - (1 - x)^b
  EXPECT_NEAR(incomplete_beta(0.2, 1.0, 3.0), 1.0 - std::pow(0.8, 3), 1e-14);
  // symmetry
  EXPECT_NEAR(incomplete_beta(0.35, 2.5, 4.5), 1.0 - incomplete_beta(0.65, 4.5, 2.5), 1e-14);
}

TEST(Statistics, PairedTTestByHand) {
  // differences 3, 2, 3, 2, 2: mean 2.4, sd sqrt(0.3), t = 2.4 / (sqrt(0.3) / sqrt(5)) = 9.7980, df 4
  const auto r = paired_t_test({8, 7, 9, 6, 8}, {5, 5, 6, 4, 6});
  EXPECT_NEAR(r.mean_difference, 2.4, 1e-12);
  EXPECT_NEAR(r.t, 2.4 / (std::sqrt(0.3) / std::sqrt(5.0)), 1e-12);
  EXPECT_EQ(r.df, 4);
  EXPECT_NEAR(r.mean_a, 7.6, 1e-12);
  // df = 4 closed form: two-sided p = 1 - (3/2) s + (1/2) s^3 ... with s = t / sqrt(t^2 + 4): p = 1 - s (3 - s^2) / 2
  const double s = r.t / std::sqrt(r.t * r.t + 4.0);
  EXPECT_NEAR(r.p_two_sided, 1.0 - s * (3.0 - s * s) / 2.0, 1e-12);
}

TEST(Statistics, SmallDegreesOfFreedomAgainstTheirCdfs) {
  // df = 1 (two pairs): Cauchy, p = 1 - (2/π) atan|t|; far in the tail p ≈ 2 / (π t)
  const auto one = paired_t_test({10, 1e6 + 10}, {0, 1e6 - 1e-4});
  EXPECT_NEAR(one.p_two_sided, 1.0 - 2.0 / M_PI * std::atan(std::abs(one.t)), 1e-9 * one.p_two_sided);
  // df = 2: p = 1 - |t| / sqrt(2 + t^2)
  const auto two = paired_t_test({1.0, 2.0, 4.5}, {0.0, 0.5, 1.0});
  EXPECT_NEAR(two.p_two_sided, 1.0 - std::abs(two.t) / std::sqrt(2.0 + two.t * two.t), 1e-12);
  // identical samples: no evidence at all
  EXPECT_EQ(paired_t_test({1, 2, 3}, {1, 2, 3}).p_two_sided, 1.0);
}
