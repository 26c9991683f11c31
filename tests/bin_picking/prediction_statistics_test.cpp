// The pick experiment's statistics against hand-worked cases and a second method: ROC AUC (Mann-Whitney, DeLong),
// Spearman's ρ (Fisher z), exact McNemar, Wilson.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "pinch/bin_picking/statistics.h"

using namespace pinch::bin_picking;

TEST(PredictionStatistics, AucOfAHandWorkedCaseWithDeLongsInterval) {
  // successes 0.9, 0.8, 0.4 against failures 0.7, 0.3: 5 of 6 pairs ordered. DeLong: V10 = {1, 1, ½}, V01 = {⅔, 1},
  // var = (1/12)/3 + (1/18)/2 = 1/18
  const Estimate a = roc_auc({0.9, 0.8, 0.4, 0.7, 0.3}, {true, true, true, false, false});
  EXPECT_NEAR(a.value, 5.0 / 6.0, 1e-12);
  EXPECT_NEAR(a.lo, 5.0 / 6.0 - 1.959963984540054 * std::sqrt(1.0 / 18.0), 1e-9);
  EXPECT_DOUBLE_EQ(a.hi, 1.0);
  EXPECT_EQ(a.n, 5);
  EXPECT_DOUBLE_EQ(roc_auc({1, 2, 3, 4}, {false, false, true, true}).value, 1.0);
  EXPECT_DOUBLE_EQ(roc_auc({1, 2, 3, 4}, {true, true, false, false}).value, 0.0);
  EXPECT_DOUBLE_EQ(roc_auc({5, 5, 5, 5}, {true, false, true, false}).value, 0.5) << "ties count half";
  EXPECT_TRUE(std::isnan(roc_auc({1, 2}, {true, true}).value)) << "no failure: undefined";
}

TEST(PredictionStatistics, AucEqualsTheRankSumFormulaOnRandomScoresWithTies) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> level(0, 9);
  std::bernoulli_distribution coin(0.4);
  std::vector<double> s;
  std::vector<bool> y;
  for (int i = 0; i < 300; ++i) s.push_back(level(rng)), y.push_back(coin(rng));
  // U from midranks: (sum of the successes' ranks - n1 (n1 + 1) / 2) / (n1 n0)
  double rank_sum = 0;
  int n1 = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (!y[i]) continue;
    ++n1;
    double below = 0, equal = 0;
    for (double t : s) below += t < s[i], equal += t == s[i];
    rank_sum += below + 0.5 * (equal + 1);
  }
  const int n0 = static_cast<int>(s.size()) - n1;
  EXPECT_NEAR(roc_auc(s, y).value, (rank_sum - 0.5 * n1 * (n1 + 1)) / (double(n1) * n0), 1e-12);
}

TEST(PredictionStatistics, SpearmanOfHandWorkedCasesWithFishersInterval) {
  const Estimate r = spearman_rho({1, 2, 3, 4, 5}, {2, 1, 4, 3, 5});  // 1 - 6·4 / (5·24)
  EXPECT_NEAR(r.value, 0.8, 1e-12);
  const double se = std::sqrt(1.06 / 2.0);
  EXPECT_NEAR(r.lo, std::tanh(std::atanh(0.8) - 1.959963984540054 * se), 1e-9);
  EXPECT_NEAR(r.hi, std::tanh(std::atanh(0.8) + 1.959963984540054 * se), 1e-9);
  EXPECT_NEAR(spearman_rho({1, 2, 3, 4, 5, 6}, {1, 4, 9, 16, 25, 36}).value, 1.0, 1e-12) << "monotone";
  EXPECT_NEAR(spearman_rho({1, 2, 3, 4, 5, 6}, {6, 5, 4, 3, 2, 1}).value, -1.0, 1e-12);
  // with ties, the Pearson correlation of the midranks: {1.5, 1.5, 3, 4} against {1.5, 3.5, 1.5, 3.5}
  EXPECT_NEAR(spearman_rho({1, 1, 2, 3}, {0, 1, 0, 1}).value, 1.0 / std::sqrt(18.0), 1e-12);
  EXPECT_TRUE(std::isnan(spearman_rho({1, 2, 3, 4}, {1, 1, 1, 1}).value));
}

TEST(PredictionStatistics, ExactMcNemarAndWilsonAgainstTheirFormulas) {
  EXPECT_NEAR(mcnemar_exact_p(0, 6), 2.0 / 64.0, 1e-12);
  EXPECT_NEAR(mcnemar_exact_p(9, 1), 2.0 * 11.0 / 1024.0, 1e-12);
  EXPECT_DOUBLE_EQ(mcnemar_exact_p(3, 3), 1.0);
  EXPECT_DOUBLE_EQ(mcnemar_exact_p(0, 0), 1.0);
  const Estimate w = wilson_share(5, 10);
  EXPECT_NEAR(w.lo, 0.23659309, 1e-6);
  EXPECT_NEAR(w.hi, 0.76340691, 1e-6);
  EXPECT_DOUBLE_EQ(wilson_share(0, 20).lo, 0.0);
  EXPECT_GT(wilson_share(0, 20).hi, 0.1);
}
