// Frames, loop counts and indices of the dense grid (paper Fig. 4 and its arc-length rule).
#include <gtest/gtest.h>

#include <random>

#include "pinch/grasp/sampling_grid.h"

using namespace pinch;

namespace {
core::Skeleton two_segments() {
  core::Skeleton s;
  s.nodes = {{0, 0, 0}, {0, 30, 0}, {10, 40, 5}};
  s.segments = {{0, 1}, {1, 2}};
  return s;
}
}  // namespace

TEST(SamplingGrid, FramesAreOrthonormalRightHandedAndPinchIsPerpendicular) {
  std::mt19937 rng(3);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    core::Skeleton s;
    s.nodes = {{n(rng), n(rng), n(rng)}, {n(rng), n(rng), n(rng)}};
    s.segments = {{0, 1}};
    const auto f = grasp::segment_frame(s, 0);
    for (double th : {0.0, 0.7, 2.9, 5.5})
      for (double ph : {0.0, 0.4, M_PI / 2, M_PI}) {
        const Eigen::Isometry3d T = grasp::grasp_pose(f, 0.3, th, ph);
        const Eigen::Matrix3d R = T.linear();
        EXPECT_NEAR((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-12);
        EXPECT_NEAR(R.determinant(), 1.0, 1e-12);
        EXPECT_NEAR(R.col(0).dot(f.t), 0.0, 1e-12) << "pinching direction must be perpendicular to the segment";
        EXPECT_NEAR((T.translation() - (f.origin + 0.3 * f.t)).norm(), 0.0, 1e-12);
      }
  }
}

TEST(SamplingGrid, ApproachSweepsFromPerpendicularToAlongTheSegment) {
  const auto s = two_segments();
  const auto f = grasp::segment_frame(s, 0);  // t = +y; least aligned world axis is x
  EXPECT_NEAR((f.u0 - Eigen::Vector3d(1, 0, 0)).norm(), 0.0, 1e-12);
  const Eigen::Isometry3d T0 = grasp::grasp_pose(f, 0, 0, 0), T90 = grasp::grasp_pose(f, 0, 0, M_PI / 2);
  EXPECT_NEAR(T0.linear().col(2).dot(f.t), 0.0, 1e-12);
  EXPECT_NEAR(T90.linear().col(2).dot(f.t), 1.0, 1e-12);
}

TEST(SamplingGrid, LoopCountsFollowThePaperFormula) {
  // Δθ = Δφ = 0.25 rad gives 25 x 13 orientations, as in the paper's 26,650 = 82 x 25 x 13
  EXPECT_EQ(grasp::loop_count(2 * M_PI - 0.25, 0.25), 25);
  EXPECT_EQ(grasp::loop_count(M_PI, 0.25), 13);
  // d = 0 .. L inclusive, with no step lost to rounding: 0.3 / 0.1 is 2.9999999999999996 in doubles
  EXPECT_EQ(grasp::loop_count(0.3, 0.1), 4);
  EXPECT_EQ(grasp::loop_count(30.0, 3.0), 11);
  EXPECT_EQ(grasp::loop_count(2.9, 3.0), 1);

  const auto s = two_segments();
  core::Params p;
  p.delta_d = 3.0;
  const auto g = grasp::make_grid(s, p, 12.0);  // R = 12 mm -> 0.25 rad
  EXPECT_DOUBLE_EQ(g.delta_theta, 0.25);
  EXPECT_EQ(g.n_theta, 25);
  EXPECT_EQ(g.n_phi, 13);
  const int n1 = static_cast<int>(std::floor(30.0 / 3.0)) + 1, n2 = static_cast<int>(std::floor(s.length(1) / 3.0)) + 1;
  EXPECT_EQ(g.n_d[0], n1);
  EXPECT_EQ(g.n_d[1], n2);
  EXPECT_EQ(g.total, static_cast<std::size_t>((n1 + n2) * 25 * 13));

  p.delta_theta = 0.5;  // an override wins over Δd / R: 0 .. 5.5 <= 2π - 0.5
  EXPECT_EQ(grasp::make_grid(s, p, 12.0).n_theta, 12);
}

TEST(SamplingGrid, AThinPartsAngleStepIsNoCoarserThanTheCap) {
  // a 6 mm wire (R = 3 mm): Δd / R = 1 rad would give 6 axial steps and ±57° neighbourhoods; it is held at π/8
  const auto s = two_segments();
  core::Params p;
  p.delta_d = 3.0;
  const auto g = grasp::make_grid(s, p, 3.0);
  EXPECT_DOUBLE_EQ(g.delta_theta, grasp::kMostAngleStep);
  EXPECT_DOUBLE_EQ(g.delta_phi, grasp::kMostAngleStep);
  EXPECT_EQ(g.n_theta, 16);  // 0 .. 15π/8
  EXPECT_EQ(g.n_phi, 9);     // 0 .. π
  EXPECT_DOUBLE_EQ(grasp::make_grid(s, p, 12.0).delta_theta, 0.25) << "a finer step than the cap is the paper's";
  p.delta_theta = p.delta_phi = 1.0;  // the user's own steps are taken as given
  EXPECT_EQ(grasp::make_grid(s, p, 3.0).n_theta, 6);
}

TEST(SamplingGrid, FlatIndexRoundTrips) {
  core::Params p;
  const auto g = grasp::make_grid(two_segments(), p, 9.0);
  for (std::size_t i = 0; i < g.total; i += 7) EXPECT_EQ(g.flat(g.index(i)), i);
  EXPECT_EQ(g.index(g.first[1]).segment, 1);
  EXPECT_EQ(g.index(g.first[1] - 1).segment, 0);
}
