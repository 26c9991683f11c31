// Clearing a bin: a row of boxes that every pick holds is emptied; boxes that every pick drops stop the loop, by
// their limit, with the boxes back at rest on the ground.
#include <gtest/gtest.h>

#include "pinch/bin_picking/clear.h"
#include "pinch/bin_picking/pile.h"
#include "support/test_paths.h"

using namespace pinch;

namespace {
constexpr double kSize[3] = {60, 30, 30};
struct Row {
  core::Mesh mesh = test::box_mesh(Eigen::Vector3d::Zero(), {kSize[0], kSize[1], kSize[2]});
  core::Skeleton skeleton;
  core::Pile pile;
  std::vector<Eigen::Isometry3d> grasps;  // straight down on the box's centre, pinching across its 30 mm
  explicit Row(int count) {
    skeleton.nodes = {{-24, 0, 0}, {24, 0, 0}};
    skeleton.segments = {{0, 1}};
    for (int i = 0; i < count; ++i) pile.poses.emplace_back(Eigen::Translation3d(0, 100.0 * i, kSize[2] / 2));
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear().col(0) = Eigen::Vector3d::UnitY();
    T.linear().col(2) = -Eigen::Vector3d::UnitZ();
    T.linear().col(1) = T.linear().col(2).cross(T.linear().col(0));
    grasps = {T};
  }
  bin_picking::ClearResult clear(const bin_picking::ClearSpec& spec) const {
    const bin_picking::PileModel model(mesh, skeleton, Eigen::Vector3d::Zero());
    return bin_picking::clear_bin(model, model.part_model(), pile, grasps, core::GripperSpec{}, spec);
  }
};
}  // namespace

TEST(Clear, ARowOfBoxesThatEveryPickHoldsIsEmptiedOnePickEach) {
  const Row row(4);
  const bin_picking::ClearResult r = row.clear({});
  EXPECT_EQ(r.stop, bin_picking::ClearStop::kEmpty);
  EXPECT_EQ(r.cleared, 4);
  EXPECT_DOUBLE_EQ(r.cleared_share(), 1.0);
  ASSERT_EQ(r.attempts.size(), 4u);
  EXPECT_EQ(r.outcomes[static_cast<int>(bin_picking::PickOutcome::kSuccess)], 4);
  // candidates are the last parts added: the last box goes first
  EXPECT_EQ(r.attempts[0].part, 3);
  EXPECT_EQ(r.attempts[0].left, 4);
  EXPECT_EQ(r.attempts[3].left, 1);
  EXPECT_TRUE(r.left.empty());
}

TEST(Clear, BoxesThatSlipStopTheLoopAndComeBackToRestOnTheGround) {
  const Row row(3);
  bin_picking::ClearSpec spec;
  spec.pick.mu = 0.05;
  spec.pick.finger_force = 10.0;  // 2μF = 1 N against a weight of 4.2 N
  const bin_picking::ClearResult r = row.clear(spec);
  // each box fails once with the set's one grasp, which is then not tried on it again: no option is left
  EXPECT_EQ(r.stop, bin_picking::ClearStop::kNoOption);
  EXPECT_EQ(r.cleared, 0);
  EXPECT_EQ(r.outcomes[static_cast<int>(bin_picking::PickOutcome::kSlipped)], 3);
  ASSERT_EQ(r.left.size(), 3u);
  for (std::size_t i = 0; i < r.left.size(); ++i) {
    EXPECT_NEAR(r.left[i].translation().z(), kSize[2] / 2, 1.0) << "box " << i << " lies on the ground again";
    EXPECT_NEAR(r.left[i].translation().y(), 100.0 * i, 25.0) << "box " << i << " fell back near where it was";
    EXPECT_GT(r.left[i].linear().col(2).z(), 0.99) << "box " << i << " lies flat";
  }
  spec.max_failures_in_a_row = 2;
  const bin_picking::ClearResult limited = row.clear(spec);
  EXPECT_EQ(limited.stop, bin_picking::ClearStop::kFailuresInARow);
  EXPECT_EQ(limited.attempts.size(), 2u);
  spec.max_failures_in_a_row = 5;
  spec.max_attempts = 1;
  EXPECT_EQ(row.clear(spec).stop, bin_picking::ClearStop::kAttemptLimit);
}

TEST(Clear, APartThatFailedWaitsUntilEveryOtherPartHasBeenTried) {
  Row row(3);
  // a second grasp on each box, the first turned half a turn about its approach: the same pinch, fingers swapped
  row.grasps.push_back(row.grasps[0] * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ()));
  bin_picking::ClearSpec spec;
  spec.pick.mu = 0.05;
  spec.pick.finger_force = 10.0;  // every pick slips
  spec.max_failures_in_a_row = 10;
  const bin_picking::ClearResult r = row.clear(spec);
  EXPECT_EQ(r.stop, bin_picking::ClearStop::kAttemptLimit) << "twice as many picks as boxes";
  std::vector<int> order;
  for (const auto& a : r.attempts) order.push_back(a.part);
  // the last box added first, then the others before its second grasp; each grasp is tried once on each box
  EXPECT_EQ(order, (std::vector<int>{2, 1, 0, 2, 1, 0}));
  for (std::size_t k = 3; k < r.attempts.size(); ++k) EXPECT_NE(r.attempts[k].grasp, r.attempts[k - 3].grasp) << k;
}

TEST(Clear, WithEveryOptionPinnedThePinnedPartIsTriedAndSaidSo) {
  Row row(0);
  // box 1 on the ground along x; box 0 across its far end, on top of it (x 10..40 against box 1's -30..30), clear
  // of the fingers at box 1's centre (x -8..8); only box 1 is a candidate
  Eigen::Isometry3d across(Eigen::Translation3d(25, 0, kSize[2] * 1.5));
  across.rotate(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()));
  row.pile.poses = {across, Eigen::Isometry3d(Eigen::Translation3d(0, 0, kSize[2] / 2))};
  bin_picking::ClearSpec spec;
  spec.evaluate.candidates = 1;
  spec.max_attempts = 1;
  const bin_picking::ClearResult plain = row.clear(spec);
  ASSERT_EQ(plain.attempts.size(), 1u);
  EXPECT_EQ(plain.attempts[0].part, 1);
  EXPECT_FALSE(plain.attempts[0].pinned) << "no lift check: nothing is pinned";
  spec.evaluate.lift_check = 5.0;  // lifted 5 mm, box 1 hits box 0
  const bin_picking::ClearResult pinned = row.clear(spec);
  ASSERT_EQ(pinned.attempts.size(), 1u) << "no option passes the lift check, and the pinned one is tried";
  EXPECT_EQ(pinned.attempts[0].part, 1);
  EXPECT_TRUE(pinned.attempts[0].pinned);
  EXPECT_EQ(pinned.attempts[0].grasp, plain.attempts[0].grasp);
}
