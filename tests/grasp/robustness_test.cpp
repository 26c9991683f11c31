// Robustness on a synthetic grid with known q: r by hand, the three robust rules, θ wrapping, σ = 0, and Q.
#include <gtest/gtest.h>

#include "pinch/grasp/robustness.h"

using namespace pinch;

namespace {
struct Grid {
  core::GridShape shape;
  std::vector<core::GraspSample> samples;
  core::GraspScores scores;
};
// one segment, 5 d x 6 θ x 5 φ, all feasible with contacts, q = 1 + 0.1 i_d + 0.01 i_φ + 0.001 i_θ
Grid make_grid() {
  Grid g;
  g.shape.n_d = {5};
  g.shape.first = {0};
  g.shape.n_theta = 6;
  g.shape.n_phi = 5;
  g.shape.total = 5 * 6 * 5;
  g.samples.resize(g.shape.total);
  g.scores.q.resize(g.shape.total);
  for (std::size_t i = 0; i < g.shape.total; ++i) {
    const auto idx = g.shape.index(i);
    g.samples[i].index = idx;
    g.samples[i].status = core::GraspStatus::kContacts;
    g.scores.q[i] = 1.0 + 0.1 * idx.i_d + 0.01 * idx.i_phi + 0.001 * idx.i_theta;
  }
  return g;
}
bool robust(const Grid& g, core::GridIndex i) { return g.scores.flags[g.shape.flat(i)] & core::GraspScores::kRobust; }
}  // namespace

TEST(Robustness, RByHandAndTheEdgesOfTheGrid) {
  Grid g = make_grid();
  grasp::score_robustness(g.shape, g.samples, {3, 3, 3}, 2.0, g.scores);
  // the 27 values around (i_d 2, θ 3, φ 2): each of d, φ, θ offsets -1..1 independently
  std::vector<double> v;
  for (int a = -1; a <= 1; ++a)
    for (int b = -1; b <= 1; ++b)
      for (int c = -1; c <= 1; ++c) v.push_back(1.0 + 0.1 * (2 + a) + 0.01 * (2 + b) + 0.001 * (3 + c));
  double mean = 0, ss = 0;
  for (double x : v) mean += x / 27;
  for (double x : v) ss += (x - mean) * (x - mean);
  const double r = 1.0 / std::sqrt(ss / 26);
  EXPECT_NEAR(g.scores.r[g.shape.flat({0, 2, 3, 2})], r, 1e-9 * r);
  EXPECT_TRUE(robust(g, {0, 2, 3, 2}));
  EXPECT_FALSE(robust(g, {0, 0, 3, 2})) << "d = 0 has no neighbour below";
  EXPECT_FALSE(robust(g, {0, 4, 3, 2})) << "the segment end has no neighbour above";
  EXPECT_FALSE(robust(g, {0, 2, 3, 0})) << "φ = 0 does not wrap";
  EXPECT_FALSE(robust(g, {0, 2, 3, 4})) << "φ = π does not wrap";
  EXPECT_TRUE(robust(g, {0, 2, 0, 2})) << "θ wraps: θ = 0 has θ = 2π - Δθ as its neighbour";
  EXPECT_TRUE(robust(g, {0, 2, 5, 2}));
  // with wrapping, θ = 0's region holds i_θ 5, 0, 1: its spread differs from the middle's
  EXPECT_NE(g.scores.r[g.shape.flat({0, 2, 0, 2})], g.scores.r[g.shape.flat({0, 2, 3, 2})]);
  // Q: normalised by the robust maxima, so the best is at most 1 and every robust Q is positive
  double best = 0;
  for (std::size_t i = 0; i < g.shape.total; ++i) {
    if (!(g.scores.flags[i] & core::GraspScores::kRobust)) {
      EXPECT_EQ(g.scores.Q[i], 0.0);
      continue;
    }
    EXPECT_GT(g.scores.Q[i], 0.0);
    best = std::max(best, g.scores.Q[i]);
  }
  EXPECT_LE(best, 1.0 + 1e-12);
}

TEST(Robustness, AMissingInfeasibleOrUnstableNeighbourRemovesRobustness) {
  const core::GridIndex centre{0, 2, 3, 2};
  {
    Grid g = make_grid();
    g.samples[g.shape.flat({0, 3, 4, 1})].status = core::GraspStatus::kCollision;  // infeasible corner neighbour
    grasp::score_robustness(g.shape, g.samples, {3, 3, 3}, 2.0, g.scores);
    EXPECT_FALSE(robust(g, centre));
    EXPECT_TRUE(robust(g, {0, 1, 0, 2})) << "a sample whose region misses the infeasible one stays robust";
  }
  {
    Grid g = make_grid();
    g.scores.q[g.shape.flat({0, 1, 2, 3})] = 0.0;  // unstable neighbour
    grasp::score_robustness(g.shape, g.samples, {3, 3, 3}, 2.0, g.scores);
    EXPECT_FALSE(robust(g, centre));
  }
  {
    Grid g = make_grid();
    g.samples[g.shape.flat({0, 2, 2, 2})].status = core::GraspStatus::kTooWide;
    grasp::score_robustness(g.shape, g.samples, {3, 3, 3}, 2.0, g.scores);
    EXPECT_FALSE(robust(g, centre));
  }
  {
    Grid g = make_grid();  // a larger region reaches further: (2, 3, 2) with ρ = 5 x 3 x 3 needs d = 0..4
    grasp::score_robustness(g.shape, g.samples, {5, 3, 3}, 2.0, g.scores);
    EXPECT_TRUE(robust(g, centre));
    EXPECT_FALSE(robust(g, {0, 1, 3, 2}));
  }
}

TEST(Robustness, ZeroSpreadTakesTheLargestFiniteR) {
  Grid g = make_grid();
  for (std::size_t i = 0; i < g.shape.total; ++i)
    if (g.samples[i].index.i_d <= 2) g.scores.q[i] = 2.0;  // flat q over d = 0..2
  grasp::score_robustness(g.shape, g.samples, {3, 3, 3}, 2.0, g.scores);
  const std::size_t flat = g.shape.flat({0, 1, 3, 2});
  ASSERT_TRUE(g.scores.flags[flat] & core::GraspScores::kSigmaZero);
  double r_max = 0;
  for (std::size_t i = 0; i < g.shape.total; ++i)
    if ((g.scores.flags[i] & core::GraspScores::kRobust) && !(g.scores.flags[i] & core::GraspScores::kSigmaZero))
      r_max = std::max(r_max, g.scores.r[i]);
  EXPECT_EQ(g.scores.r[flat], r_max);
  EXPECT_TRUE(std::isfinite(g.scores.Q[flat]));
}
