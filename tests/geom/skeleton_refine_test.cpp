// Straight-run merging and the compact part's principal axis, on analytic cases.
#include <gtest/gtest.h>

#include "pinch/describe/gripper_file.h"
#include "pinch/geom/hex_nut.h"
#include "pinch/geom/part.h"
#include "pinch/geom/skeleton_refine.h"
#include "pinch/geom/skeleton_suggestion.h"
#include "pinch/grasp/generate.h"
#include "pinch/grasp/score.h"
#include "pinch/io/json_files.h"
#include "support/test_paths.h"

using namespace pinch;

TEST(SkeletonRefine, StraightRunsMergeAndCornersStay) {
  core::Skeleton s;
  // a nearly straight chain of four 2 mm segments, then a right-angle turn into a 10 mm segment
  s.nodes = {{0, 0, 0}, {2, 0.05, 0}, {4, 0, 0}, {6, -0.05, 0}, {8, 0, 0}, {8, 10, 0}};
  s.segments = {{0, 1}, {1, 2}, {2, 3}, {3, 4}, {4, 5}};
  EXPECT_EQ(geom::merge_straight_runs(s, 0.5, 0.35), 3);
  ASSERT_EQ(s.segments.size(), 2u);
  EXPECT_NEAR(s.length(0), 8.0, 1e-12);
  EXPECT_NEAR(s.length(1), 10.0, 1e-12);
  EXPECT_EQ(s.nodes.size(), 3u);
  // a tolerance smaller than the 0.05 mm wiggle keeps every node
  core::Skeleton t;
  t.nodes = {{0, 0, 0}, {2, 0.05, 0}, {4, 0, 0}};
  t.segments = {{0, 1}, {1, 2}};
  EXPECT_EQ(geom::merge_straight_runs(t, 0.01, 0.35), 0);
  // a branch point (three segments) is never merged away
  core::Skeleton y;
  y.nodes = {{0, 0, 0}, {5, 0, 0}, {10, 0, 0}, {5, 5, 0}};
  y.segments = {{0, 1}, {1, 2}, {1, 3}};
  EXPECT_EQ(geom::merge_straight_runs(y, 1.0, 0.35), 0);
}

TEST(SkeletonRefine, TheNutGetsOneAxisThroughItsCentreThatYieldsRobustGrasps) {
  const geom::Part nut = geom::make_part(geom::make_hex_nut_mesh(), "nut.stl");
  const core::Skeleton s = geom::principal_axes_skeleton(nut.solid(), nut.report.centre_of_mass, 3.0);
  ASSERT_EQ(s.segments.size(), 1u);
  // 2 steps of delta_d, centred on the centre of mass (in the bore), in the nut's mid-plane
  EXPECT_NEAR(s.length(0), 6.0, 1e-6);
  EXPECT_NEAR(((s.nodes[0] + s.nodes[1]) / 2 - nut.report.centre_of_mass).norm(), 0.0, 1e-9);
  EXPECT_NEAR(s.nodes[0].z(), 0.0, 1e-9);
  // the suggestion takes it (the nut fits between 50 mm fingers), and Table I's parameters give robust grasps
  const geom::SkeletonSuggestion g = geom::suggest_skeleton(nut);
  EXPECT_EQ(g.method, "principal axis");
  ASSERT_EQ(g.skeleton.segments.size(), 1u);
  const core::GraspSet set = grasp::generate_grasps(
      nut, g.skeleton, describe::read_gripper_file(test::source_path("assets/grippers/parallel_jaw_50.json")), core::Params{});
  core::GraspSet scored = set;
  grasp::score_grasps(scored, core::Params{});
  EXPECT_GT(scored.scores.count(core::GraspScores::kRobust), 0u);
  // deterministic: the same mesh gives the same nodes, bit for bit
  const geom::SkeletonSuggestion again = geom::suggest_skeleton(nut);
  EXPECT_EQ(again.skeleton.nodes, g.skeleton.nodes);
}

namespace {
// a cube of side `side` centred on the origin, turned by `turn`: twelve triangles, each face cut along the
// diagonal that meets the corners (-,-,-) and (+,+,+), the cut that used to pull the first axis onto that diagonal
core::Mesh turned_cube(double side, const Eigen::Matrix3d& turn) {
  core::Mesh m;
  for (int i = 0; i < 8; ++i)
    m.vertices.push_back(turn * (0.5 * side * Eigen::Vector3d(i & 4 ? 1 : -1, i & 2 ? 1 : -1, i & 1 ? 1 : -1)));
  m.triangles = {{0, 1, 3}, {0, 3, 2}, {4, 6, 7}, {4, 7, 5}, {0, 4, 5}, {0, 5, 1},
                 {2, 3, 7}, {2, 7, 6}, {0, 2, 6}, {0, 6, 4}, {1, 5, 7}, {1, 7, 3}};
  return m;
}
}  // namespace

TEST(SkeletonRefine, ACubesAxisRunsAlongAFaceNormalHoweverItIsCutOrTurned) {
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  for (const Eigen::Matrix3d& r : {Eigen::Matrix3d(Eigen::Matrix3d::Identity()), turn}) {
    const geom::Part cube = geom::make_part(turned_cube(38.0, r), "cube.stl");
    const core::Skeleton s = geom::principal_axes_skeleton(cube.solid(), cube.report.centre_of_mass, 3.0);
    ASSERT_EQ(s.segments.size(), 1u);
    const Eigen::Vector3d axis = (s.nodes[1] - s.nodes[0]).normalized();
    // along one of the turned cube's face normals, not a body diagonal (|cos| 0.577 to each)
    const double along = (r.transpose() * axis).cwiseAbs().maxCoeff();
    EXPECT_NEAR(along, 1.0, 1e-6);
    // a 38 mm cube in 50 mm fingers: pinches across that axis meet two faces square on, and hold
    core::GraspSet set = grasp::generate_grasps(
        cube, s, describe::read_gripper_file(test::source_path("assets/grippers/parallel_jaw_50.json")), core::Params{});
    grasp::score_grasps(set, core::Params{});
    EXPECT_GT(set.scores.count(core::GraspScores::kRobust), 100u);
  }
}
