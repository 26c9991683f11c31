// Candidate rating on a hand-built pile where every grasp's blocker is known from the dimensions.
#include <gtest/gtest.h>

#include "pinch/bin_picking/evaluate.h"
#include "pinch/core/grasp_selection.h"
#include "pinch/sensing/pose_estimation.h"
#include "support/test_paths.h"

using namespace pinch;

namespace {
// top-down grasp (a = -z) pinching along y, gripper origin `height` above the part frame's origin
Eigen::Isometry3d top_down(double height) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear().col(0) = Eigen::Vector3d(0, 1, 0);   // p
  T.linear().col(1) = Eigen::Vector3d(1, 0, 0);   // a x p
  T.linear().col(2) = Eigen::Vector3d(0, 0, -1);  // a
  T.translation() = Eigen::Vector3d(0, 0, height);
  return T;
}
// horizontal approach along +x pinching along z: the lower finger goes below the ground
Eigen::Isometry3d from_the_side() {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear().col(0) = Eigen::Vector3d(0, 0, 1);
  T.linear().col(1) = Eigen::Vector3d(0, -1, 0);
  T.linear().col(2) = Eigen::Vector3d(1, 0, 0);
  return T;
}
Eigen::Isometry3d at(double x, double y, double z) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(x, y, z);
  return T;
}
}  // namespace

TEST(Evaluate, HandBuiltPile) {
  // two 60 x 20 x 10 bars on the ground, 10 mm apart along y
  const core::Mesh bar = test::box_mesh({0, 0, 0}, {60, 20, 10});
  core::Pile pile;
  pile.poses = {at(0, 0, 5), at(0, 30, 5)};
  const core::GripperSpec g;  // 50 mm opening, 8 mm fingers, fingertips 10 mm ahead of the grasp point
  const collide::SceneCollider scene(bar, pile.poses, g);
  // G0: fingertips at z = 7, finger 2 spans y 25..33 beside part 0: it reaches down into part 1 (y 20..40, z 0..10)
  // G1: the lower finger goes under the ground
  // G2: fingertips at z = 11, above both bars: free
  const std::vector<Eigen::Isometry3d> grasps = {top_down(12), from_the_side(), top_down(16)};
  EXPECT_EQ(scene.blocker(pile.poses[0] * grasps[0], 0), collide::Blocker::of_part(1));
  EXPECT_EQ(scene.blocker(pile.poses[1] * grasps[0], 1), collide::Blocker::of_part(0));
  EXPECT_EQ(scene.blocker(pile.poses[0] * grasps[1], 0), collide::Blocker{collide::Blocker::Kind::kGround});
  EXPECT_EQ(scene.blocker(pile.poses[0] * grasps[2], 0), collide::Blocker{});

  const bin_picking::PileRating r = bin_picking::evaluate_pile(scene, pile, grasps, {2, 0.0});
  ASSERT_EQ(r.valid_options(), 2);
  EXPECT_EQ(r.ranked[0].part, 1) << "a tie goes to the part added later (nearer the top)";
  for (const auto& c : r.all) {
    EXPECT_EQ(c.free_grasps, std::vector<int>{2});
    EXPECT_EQ(c.best, 2);
    EXPECT_EQ(c.blocked_by[1], collide::Blocker{collide::Blocker::Kind::kGround});
    EXPECT_EQ(c.blocked_by[0], collide::Blocker::of_part(1 - c.part));
  }
  // only the last candidate considered
  EXPECT_EQ(bin_picking::evaluate_pile(scene, pile, grasps, {1, 0.0}).all.size(), 1u);
  // without G2 nothing is free: both eliminated
  EXPECT_EQ(bin_picking::evaluate_pile(scene, pile, {grasps[0], grasps[1]}, {2, 0.0}).valid_options(), 0);
}

TEST(Evaluate, TheRatingAsShownNumbersOptionsAndMarksEliminatedCandidates) {
  // three bars in a row 10 mm apart: on each, G0's inner finger reaches down into the middle bar or from it into an
  // outer one; G1 is free on all three: a three-way tie, ranked later part first
  const core::Mesh bar = test::box_mesh({0, 0, 0}, {60, 20, 10});
  core::Pile pile;
  pile.poses = {at(0, 0, 5), at(0, 30, 5), at(0, 60, 5)};
  const core::GripperSpec g;
  const std::vector<Eigen::Isometry3d> grasps = {top_down(12), top_down(16)};
  const collide::SceneCollider scene(bar, pile.poses, g);
  const bin_picking::PileRating r = bin_picking::evaluate_pile(scene, pile, grasps, {3, 0.0});
  const core::PileOptions shown = bin_picking::rate_for_display(bar, pile, g, grasps, 3);
  EXPECT_EQ(shown.rank, (std::vector<int>{3, 2, 1}));
  for (std::size_t k = 0; k < r.ranked.size(); ++k) EXPECT_EQ(shown.rank[r.ranked[k].part], int(k) + 1);
  ASSERT_TRUE(shown.first_gripper);
  EXPECT_TRUE(shown.first_gripper->isApprox(pile.poses[r.ranked[0].part] * grasps[r.ranked[0].best]));
  // two candidates only (the last two added): the first part is not a candidate, 0
  EXPECT_EQ(bin_picking::rate_for_display(bar, pile, g, grasps, 2).rank[0], 0);
  // with G0 alone every candidate is blocked: all eliminated, -1, and no gripper shown
  const core::PileOptions none = bin_picking::rate_for_display(bar, pile, g, {grasps[0]}, 3);
  EXPECT_EQ(none.rank, (std::vector<int>{-1, -1, -1}));
  EXPECT_FALSE(none.first_gripper);
}

TEST(Evaluate, OptionsRankByFreeGraspsOrByTheLoadResistanceOfTheirBestGrasp) {
  auto option = [](int part, int free, double lambda) {
    bin_picking::CandidateRating c;
    c.part = part;
    c.free_grasps.assign(free, 0);
    c.lambda = lambda;
    return c;
  };
  const std::vector<bin_picking::CandidateRating> options = {option(3, 5, 1.2), option(4, 2, 3.0), option(5, 2, 3.0), option(6, 1, 0.4)};
  auto parts = [](std::vector<bin_picking::CandidateRating> o, bin_picking::OptionOrder order) {
    bin_picking::rank_options(o, order);
    std::vector<int> p;
    for (const auto& c : o) p.push_back(c.part);
    return p;
  };
  // the paper's: most free grasps, a tie to the part added later
  EXPECT_EQ(parts(options, bin_picking::OptionOrder::kMostFreeGrasps), (std::vector<int>{3, 5, 4, 6}));
  // for picks that hold: the largest λ first, then the same tie-breaks
  EXPECT_EQ(parts(options, bin_picking::OptionOrder::kLoadResistance), (std::vector<int>{5, 4, 3, 6}));
  // λ beyond kLambdaEnough is enough: such options are equals, ranked by the paper's count
  const double enough = bin_picking::kLambdaEnough;
  const std::vector<bin_picking::CandidateRating> strong = {option(7, 1, 2.0 * enough), option(8, 4, 1.1 * enough),
                                                            option(9, 9, 0.9 * enough), option(10, 4, enough)};
  EXPECT_EQ(parts(strong, bin_picking::OptionOrder::kLoadResistance), (std::vector<int>{10, 8, 7, 9}));
}

TEST(Evaluate, WallsAndPinnedParts) {
  const core::Mesh bar = test::box_mesh({0, 0, 0}, {60, 20, 10});
  core::Pile pile;
  // part 2 lies across the gap, on top of both; part 3 lies beside part 0, 1 mm into it (as a pile's physics leaves
  // parts)
  pile.poses = {at(0, 0, 5), at(0, 30, 5), at(0, 15, 15), at(0, -19, 5)};
  core::BinWalls walls;
  walls.present = true;
  walls.half_width = 35.0;
  const collide::SceneCollider scene(bar, pile.poses, core::GripperSpec{}, walls);
  // on part 1 (y 20..40) a top-down pinch along y puts finger 2 at y 55..63, past the wall at 35
  EXPECT_EQ(scene.blocker(pile.poses[1] * top_down(16), 1), collide::Blocker{collide::Blocker::Kind::kWall});
  // lifted 5 mm, part 0 hits part 2 resting on it; part 2 is free to go
  EXPECT_FALSE(scene.part_blocker(0, at(0, 0, 10)).free());
  EXPECT_EQ(scene.part_blocker(2, at(0, 15, 20)), collide::Blocker{});
  EXPECT_EQ(scene.lift_blocker(0, 5.0), collide::Blocker::of_part(2));
  EXPECT_EQ(scene.lift_blocker(1, 5.0), collide::Blocker::of_part(2));
  EXPECT_EQ(scene.lift_blocker(2, 5.0), collide::Blocker{});
  // part 3, lifted, still overlaps part 0 beside it, as it does lowered: it rubs along part 0, nothing holds it down
  EXPECT_EQ(scene.part_blocker(3, at(0, -19, 10)), collide::Blocker::of_part(0));
  EXPECT_EQ(scene.lift_blocker(3, 5.0), collide::Blocker{});
  EXPECT_EQ(scene.lift_blocker(0, 5.0), collide::Blocker::of_part(2)) << "part 3 beside it does not pin it either";
  bin_picking::EvaluateOptions o{4, 5.0};
  const auto r = bin_picking::evaluate_pile(scene, pile, {top_down(40)}, o);
  for (const auto& c : r.all) EXPECT_EQ(c.pinned, c.part == 0 || c.part == 1) << "part " << c.part;
}

TEST(Evaluate, TheLiftCheckSweepsTheWholeHeight) {
  const core::Mesh bar = test::box_mesh({0, 0, 0}, {60, 20, 10});
  core::Pile pile;
  // part 0 on the ground (z 0..10); part 1 held 7 mm above it (z 17..27, 5 mm aside), as on a neighbour's rim; part 2 beside
  // part 0, 1 mm into it. Lifted 30 mm, part 0 passes through part 1 from 7 mm on, and at the lift's end
  // (z 30..40) it is clear of it again: a test at the end alone would let it through
  pile.poses = {at(0, 0, 5), at(0, 5, 22), at(0, -19, 5)};
  const collide::SceneCollider scene(bar, pile.poses, core::GripperSpec{}, core::BinWalls{});
  EXPECT_EQ(scene.part_blocker(0, at(0, 0, 35)), collide::Blocker{}) << "the lift's end is clear";
  EXPECT_EQ(scene.lift_blocker(0, 5.0), collide::Blocker{});
  EXPECT_EQ(scene.lift_blocker(0, 8.0), collide::Blocker::of_part(1)) << "the last, shorter step is tested too";
  EXPECT_EQ(scene.lift_blocker(0, 30.0), collide::Blocker::of_part(1));
  EXPECT_EQ(scene.lift_blocker(2, 30.0), collide::Blocker{}) << "part 0 beside it rubs along; part 1 is not above it";
}

TEST(Evaluate, ApproachPathAndReachCone) {
  const core::Mesh bar = test::box_mesh({0, 0, 0}, {60, 20, 10});
  core::Pile pile;
  // part 1 hangs 150 mm above part 0: the final pose on part 0 is free, the way down to it is not
  pile.poses = {at(0, 0, 5), at(0, 0, 150)};
  const collide::SceneCollider scene(bar, pile.poses, core::GripperSpec{});
  const std::vector<Eigen::Isometry3d> grasps = {top_down(16)};
  bin_picking::EvaluateOptions o{2, 0.0};
  EXPECT_EQ(bin_picking::evaluate_pile(scene, pile, grasps, o).all[0].free_grasps.size(), 1u);
  o.approach_path = 100.0;
  EXPECT_EQ(bin_picking::evaluate_pile(scene, pile, grasps, o).all[0].blocked_by[0], collide::Blocker::of_part(1));
  // straight down passes any cone; from the side fails a 45 degree cone
  o = {2, 0.0};
  o.reach_cone_deg = 45.0;
  Eigen::Isometry3d tilted = top_down(16);
  tilted.linear() = Eigen::AngleAxisd(M_PI / 3, Eigen::Vector3d::UnitY()).toRotationMatrix() * tilted.linear();
  const auto r = bin_picking::evaluate_pile(scene, pile, {top_down(16), tilted}, o);
  EXPECT_EQ(r.all[0].blocked_by[0], collide::Blocker{});
  EXPECT_EQ(r.all[0].blocked_by[1], collide::Blocker{collide::Blocker::Kind::kUnreachable});
}

// A grasp set closed under the part's symmetries rates a part the same whichever of its symmetric poses it lies
// in; the set as generated loses its grasps when the part lies upside down.
TEST(Evaluate, ASetClosedUnderThePartsSymmetriesRatesEverySymmetricPoseAlike) {
  const core::Mesh bar = test::box_mesh({0, 0, 0}, {60, 20, 10});
  const std::vector<Eigen::Isometry3d> turns = sensing::part_symmetries(bar);
  ASSERT_EQ(turns.size(), 4u);  // the identity and the half turns about the bar's three axes
  core::GraspSelection set;
  set.grasps.push_back({{0, 0, 0, 0}, top_down(15.0), 0.1, 1.0, 0.5, 2.0, {}});
  set.grasps.push_back({{0, 1, 0, 0}, at(20, 0, 0) * top_down(15.0), 0.1, 1.0, 0.4, 2.0, {}});
  core::close_under_symmetries(set, turns);
  ASSERT_EQ(set.grasps.size(), 8u);
  ASSERT_EQ(set.symmetries.size(), 3u);
  for (std::size_t i = 0; i < set.grasps.size(); ++i) {
    const auto& g = set.grasps[i];
    EXPECT_EQ(g.symmetry, static_cast<int>(i % 4)) << "each grasp, then its three images";
    const Eigen::Isometry3d generated = set.grasps[i - i % 4].pose;
    const Eigen::Isometry3d expected = g.symmetry ? set.symmetries[g.symmetry - 1] * generated : generated;
    EXPECT_TRUE(g.pose.isApprox(expected, 1e-12));
    EXPECT_EQ(g.Q, set.grasps[i - i % 4].Q);
  }
  std::vector<Eigen::Isometry3d> generated{set.grasps[0].pose, set.grasps[4].pose}, closed;
  for (const auto& g : set.grasps) closed.push_back(g.pose);
  const core::GripperSpec gripper;
  for (const Eigen::Isometry3d& S : turns) {
    core::Pile pile;
    pile.poses = {at(0, 0, 5) * S};  // the same bar in the same place, its frame turned
    const collide::SceneCollider scene(bar, pile.poses, gripper);
    const auto free_of = [&](const std::vector<Eigen::Isometry3d>& grasps) {
      return bin_picking::evaluate_pile(scene, pile, grasps, {}).all.at(0).free_grasps.size();
    };
    EXPECT_EQ(free_of(closed), 4u) << "each grasp from above in two of its four images, whichever way up";
    const bool upright = (S.linear() * Eigen::Vector3d::UnitZ()).z() > 0;
    EXPECT_EQ(free_of(generated), upright ? 2u : 0u);
  }
}
