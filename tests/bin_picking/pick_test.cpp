// Simulated picks, analytic cases: a steel box held or slipping as 2μF compares with its weight, a long bar gripped
// far from its centre of mass turning out, an approach through a neighbour failing before any physics; and on the
// con-rod, grasps with q = 0 failing more often than the top 10 % by Q.
#include <gtest/gtest.h>

#include "pinch/bin_picking/grasp_loads.h"
#include "pinch/bin_picking/pick.h"
#include "pinch/collide/scene_collider.h"
#include "pinch/describe/gripper_file.h"
#include "support/pick_parts.h"
#include "support/test_paths.h"
#include "pinch/bin_picking/evaluate.h"
#include "pinch/geom/part.h"
#include "pinch/grasp/generate.h"
#include "pinch/grasp/score.h"
#include "pinch/grasp/select.h"
#include "pinch/io/grasp_selection_file.h"
#include "pinch/io/json_files.h"
#include "pinch/io/pile_file.h"

using namespace pinch;

namespace {
using test::BoxPart;
using test::on_ground;
using test::top_down;
bin_picking::PickResult pick_box(const BoxPart& box, const Eigen::Vector3d& at, const bin_picking::PickSpec& spec,
                                  const core::GripperSpec& gripper = {}) {
  const bin_picking::PileModel model(box.mesh, box.skeleton, Eigen::Vector3d::Zero());
  core::Pile pile;
  pile.poses = {on_ground(box)};
  return bin_picking::simulate_pick(model, pile, 0, top_down(at), gripper, spec);
}
// the CAD con-rod with parallel_jaw_50, generated and scored with Table I
struct ScoredConrod {
  const geom::Part part = geom::load_part(test::source_path("assets/parts/conrod/conrod.stl"), io::Units::kMillimetre);
  const core::Skeleton skeleton = io::read_skeleton(test::source_path("assets/parts/conrod/skeleton.json"));
  const core::GripperSpec gripper = describe::read_gripper_file(test::source_path("assets/grippers/parallel_jaw_50.json"));
  const core::Params params{};
  const core::GraspSet set = scored();

 private:
  core::GraspSet scored() const {
    core::GraspSet s = grasp::generate_grasps(part, skeleton, gripper, params);
    grasp::score_grasps(s, params);
    return s;
  }
};
}  // namespace

TEST(Pick, ABoxGraspedAcrossTwoFacesWithMuHalfIsLiftedAndHeld) {
  const BoxPart box({60, 30, 30});
  const bin_picking::PickSpec spec;  // μ = 0.5, 40 N a finger: 2μF = 40 N against a weight of 4.2 N
  const auto r = pick_box(box, {0, 0, 15}, spec);
  EXPECT_EQ(r.outcome, bin_picking::PickOutcome::kSuccess) << name(r.outcome);
  EXPECT_NEAR(r.mass, 7850 * 60 * 30 * 30 * 1e-9, 1e-6);
  EXPECT_NEAR(r.lifted, spec.lift_height, 5.0);
  EXPECT_LT(r.hold_slip, 1.0);
  EXPECT_NEAR(r.grip_width, 30.0, 1.5) << "the pads stop on the box's faces";
}

TEST(Pick, EachRealHandLiftsTheBoxOnItsPadsAndSlipsBelowItsWeightOverTwoMu) {
  const BoxPart box({60, 30, 30});
  for (const std::string name : {"franka_hand", "schunk_wsg_50", "robotiq_2f_85"}) {
    SCOPED_TRACE(name);
    const core::GripperSpec hand = describe::read_gripper_file(test::source_path("assets/grippers/" + name + ".json"));
    bin_picking::PickSpec spec;
    // Psi_g's centre 5 mm below the box's top face: the pads (17.6 to 37.5 mm tall) close on its sides
    const auto held = pick_box(box, {0, 0, 25}, spec, hand);
    EXPECT_EQ(held.outcome, bin_picking::PickOutcome::kSuccess) << bin_picking::name(held.outcome);
    EXPECT_NEAR(held.grip_width, 30.0, 1.5) << "the pad hulls stop on the box's faces";
    EXPECT_NEAR(held.lifted, spec.lift_height, 5.0);
    spec.mu = 0.05;
    spec.finger_force = 0.5 * 7850 * 60 * 30 * 30 * 1e-9 * 9.81 / (2 * spec.mu);
    const auto slips = pick_box(box, {0, 0, 25}, spec, hand);
    EXPECT_EQ(slips.outcome, bin_picking::PickOutcome::kSlipped) << bin_picking::name(slips.outcome);
  }
}

TEST(Pick, WithLittleFrictionTheBoxSlipsBelowItsWeightOverTwoMuAndHoldsAboveIt) {
  const BoxPart box({60, 30, 30});
  bin_picking::PickSpec spec;
  spec.mu = 0.05;
  const double weight = 7850 * 60 * 30 * 30 * 1e-9 * 9.81, threshold = weight / (2 * spec.mu);  // 41.6 N
  spec.finger_force = 0.5 * threshold;
  const auto slips = pick_box(box, {0, 0, 15}, spec);
  EXPECT_EQ(slips.outcome, bin_picking::PickOutcome::kSlipped) << name(slips.outcome);
  EXPECT_LT(slips.lifted, 50.0);
  spec.finger_force = 2.0 * threshold;
  const auto holds = pick_box(box, {0, 0, 15}, spec);
  EXPECT_EQ(holds.outcome, bin_picking::PickOutcome::kSuccess) << name(holds.outcome);
  // static friction sticks: under a steady load below its limit the part does not creep along the pads, even close
  // to the limit (the lift's acceleration takes a fifth of the margin at 1.5 times the threshold)
  EXPECT_LT(holds.hold_slip, 0.2);
  spec.finger_force = 1.5 * threshold;
  const auto near_limit = pick_box(box, {0, 0, 15}, spec);
  EXPECT_EQ(near_limit.outcome, bin_picking::PickOutcome::kSuccess) << name(near_limit.outcome);
  EXPECT_LT(near_limit.hold_slip, 0.2) << "moved " << near_limit.hold_slip << " mm against the fingers";
}

TEST(Pick, ALongBarGraspedFarFromItsCentreOfMassRotatesOut) {
  const BoxPart bar({240, 20, 20});
  const auto near = pick_box(bar, {0, 0, 10}, {});
  EXPECT_EQ(near.outcome, bin_picking::PickOutcome::kSuccess) << name(near.outcome);
  const auto far = pick_box(bar, {100, 0, 10}, {});
  EXPECT_EQ(far.outcome, bin_picking::PickOutcome::kRotatedOut) << name(far.outcome);
  EXPECT_GT(far.hold_rotation, 5.0);
}

TEST(Pick, AnApproachThroughANeighbourFailsOnTheApproach) {
  const BoxPart box({60, 30, 30});
  const bin_picking::PileModel model(box.mesh, box.skeleton, Eigen::Vector3d::Zero());
  core::Pile pile;
  pile.poses = {on_ground(box), on_ground(box, 0, 40)};  // the neighbour stands where finger 2 comes down
  const auto r = bin_picking::simulate_pick(model, pile, 0, top_down({0, 0, 15}), core::GripperSpec{}, {});
  EXPECT_EQ(r.outcome, bin_picking::PickOutcome::kCollidedOnApproach) << name(r.outcome);
  EXPECT_EQ(r.blocker, collide::Blocker::of_part(1));
  pile.poses[1] = on_ground(box, 0, 70);  // moved clear: the same grasp succeeds
  EXPECT_EQ(bin_picking::simulate_pick(model, pile, 0, top_down({0, 0, 15}), core::GripperSpec{}, {}).outcome,
            bin_picking::PickOutcome::kSuccess);
}

TEST(Pick, OnTheConrodGraspsWithZeroStabilitySucceedLessOftenThanTheTopTenPercent) {
#if defined(PINCH_ADDRESS_SANITIZED) || defined(PINCH_THREAD_SANITIZED)
  // a statistic over tens of picks: 15 minutes under ASan, where the analytic cases above and the pick CLI test
  // already run every line of the pick; it runs in the suite's first (Release) stage
  GTEST_SKIP() << "statistical: run in the Release stage";
#endif
  // the CAD con-rod's grasps on two 25-part piles: every free grasp of every option, up to 20 picks a group
  const ScoredConrod c;
  const geom::Part& part = c.part;
  const core::Skeleton& skeleton = c.skeleton;
  const core::GripperSpec& gripper = c.gripper;
  const core::Params& params = c.params;
  const core::GraspSet& set = c.set;
  std::vector<Eigen::Isometry3d> top, zero;
  for (std::size_t i : grasp::top_by_quality(set, 10.0)) top.push_back(set.samples[i].pose);
  // every 8th feasible sample with q = 0: as many as the top 10 % has, about, not thousands to rate on every pile
  for (std::size_t i = 0, n = 0; i < set.samples.size(); ++i)
    if (set.samples[i].status == core::GraspStatus::kContacts && set.scores.q[i] == 0.0 && n++ % 8 == 0)
      zero.push_back(set.samples[i].pose);
  ASSERT_GT(top.size(), 10u);
  ASSERT_GT(zero.size(), 10u);
  std::printf("%zu grasps in the top 10 %%, %zu with q = 0\n", top.size(), zero.size());
  const bin_picking::PileModel model(part.solid(), skeleton, part.report.centre_of_mass);
  constexpr int kPiles = 2, kPicks = 10;
  auto success_rate = [&](const std::vector<Eigen::Isometry3d>& grasps, int& tried) {
    int succeeded = 0;
    tried = 0;
    for (unsigned seed = 1; seed <= kPiles; ++seed) {
      core::PileSpec spec;
      spec.seed = seed;
      const core::Pile pile = bin_picking::simulate_pile(model, spec);
      const collide::SceneCollider scene(part.mesh, pile.poses, gripper);
      for (const auto& option : bin_picking::evaluate_pile(scene, pile, grasps).ranked)
        for (std::size_t k = 0; k < option.free_grasps.size() && tried < kPicks * static_cast<int>(seed); k += 3, ++tried)
          succeeded += bin_picking::simulate_pick(model, pile, option.part, pile.poses[option.part] * grasps[option.free_grasps[k]],
                                                  gripper, {}).outcome == bin_picking::PickOutcome::kSuccess;
    }
    return tried ? double(succeeded) / tried : 0.0;
  };
  int n_top = 0, n_zero = 0;
  const double top_rate = success_rate(top, n_top), zero_rate = success_rate(zero, n_zero);
  std::printf("top 10 %% by Q: %.2f of %d picks succeeded; q = 0: %.2f of %d\n", top_rate, n_top, zero_rate, n_zero);
  ASSERT_GE(n_top, kPicks);
  ASSERT_GE(n_zero, kPicks);
  EXPECT_GT(top_rate, zero_rate);
}

TEST(Pick, ThePlannerForHoldRanksTheConrodsOptionsByTheLambdaOfTheirBestGraspAsTheyLie) {
  const ScoredConrod c;
  std::vector<Eigen::Isometry3d> grasps;
  for (std::size_t i : grasp::top_by_quality(c.set, 50.0)) grasps.push_back(c.set.samples[i].pose);
  const bin_picking::PileModel model(c.part.solid(), c.skeleton, c.part.report.centre_of_mass);
  core::PileSpec spec;
  spec.seed = 2;
  const core::Pile pile = bin_picking::simulate_pile(model, spec);
  const collide::SceneCollider scene(c.part.mesh, pile.poses, c.gripper);
  const bin_picking::GraspLoads loads = bin_picking::make_grasp_loads(c.part, c.gripper, c.params.epsilon, {}, grasps);
  const bin_picking::PileRating paper = bin_picking::evaluate_pile(scene, pile, grasps);
  const bin_picking::PileRating planned = bin_picking::evaluate_pile(scene, pile, grasps, bin_picking::planned_for_hold({}, &loads));
  ASSERT_GE(planned.valid_options(), 2);
  EXPECT_LE(planned.valid_options(), paper.valid_options()) << "the lift check and the reach cone only take options away";
  for (std::size_t k = 0; k < planned.ranked.size(); ++k) {
    const bin_picking::CandidateRating& c = planned.ranked[k];
    SCOPED_TRACE("option " + std::to_string(k) + ", c.part " + std::to_string(c.part));
    EXPECT_FALSE(c.pinned);
    if (k > 0) EXPECT_LE(c.lambda, planned.ranked[k - 1].lambda);
    double largest = 0.0;
    for (int g : c.free_grasps) {
      largest = std::max(largest, loads.in_pile(g, pile.poses[c.part].linear()).lambda);
      EXPECT_GE(-(pile.poses[c.part] * grasps[g]).linear().col(2).z(), std::cos(bin_picking::kPlanReachCone * M_PI / 180.0) - 1e-12);
    }
    EXPECT_DOUBLE_EQ(c.lambda, largest) << "its best grasp is its free grasp of largest lambda";
    EXPECT_DOUBLE_EQ(loads.in_pile(c.best, pile.poses[c.part].linear()).lambda, largest);
  }
}
