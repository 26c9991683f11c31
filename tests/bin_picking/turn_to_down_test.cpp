// Grasps moved online: turned toward a straight-down pick (its geometry, a tilted grasp of a box), raised off the ground.
#include <gtest/gtest.h>

#include "pinch/bin_picking/evaluate.h"
#include "pinch/bin_picking/grasp_loads.h"
#include "pinch/bin_picking/pick.h"
#include "pinch/bin_picking/turn_to_down.h"
#include "pinch/collide/scene_collider.h"
#include "pinch/geom/part.h"
#include "support/pick_parts.h"

using namespace pinch;

namespace {
// The gripper straight down at `at` (pinching along world y), turned by `angle` about its third axis: its approach
// and its pinching axis both tilt by `angle`.
Eigen::Isometry3d tilted(const Eigen::Vector3d& at, double angle) {
  return test::top_down(at) * Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitY());
}
double tilt_of(const Eigen::Isometry3d& T) { return std::acos(std::clamp(-T.linear()(2, 2), -1.0, 1.0)); }
}  // namespace

TEST(TurnToDown, ATiltedGraspTurnsAboutThePivotToStraightDownWithAHorizontalPinchingAxis) {
  const Eigen::Vector3d pivot(3, -2, 15);
  // tilted 0.3 rad about its third axis, then turned 0.2 rad about the approach: p is 0.3 rad off the horizontal
  const Eigen::Isometry3d T = tilted({0, 0, 15}, 0.3) * Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitZ());
  const Eigen::Isometry3d turned = bin_picking::turned_toward_down(T, pivot, 1.0);
  EXPECT_NEAR(turned.linear()(2, 2), -1.0, 1e-12) << "approach straight down";
  EXPECT_NEAR(turned.linear()(2, 0), 0.0, 1e-12) << "pinching axis horizontal";
  EXPECT_NEAR(turned.linear().determinant(), 1.0, 1e-12);
  // the pinching axis keeps its heading: its horizontal part, normalised
  Eigen::Vector3d p = T.linear().col(0);
  p.z() = 0;
  EXPECT_LT((turned.linear().col(0) - p.normalized()).norm(), 1e-12);
  // a rigid turn about the pivot: the pivot is where it was in the gripper's frame
  EXPECT_LT((turned.inverse() * pivot - T.inverse() * pivot).norm(), 1e-9);
  // limited, the turn is by exactly the limit, about the same axis, and the approach tilts less
  const Eigen::Isometry3d part_way = bin_picking::turned_toward_down(T, pivot, 0.1);
  EXPECT_NEAR(Eigen::AngleAxisd(part_way.linear() * T.linear().transpose()).angle(), 0.1, 1e-12);
  EXPECT_LT(tilt_of(part_way), tilt_of(T));
  const Eigen::AngleAxisd full(turned.linear() * T.linear().transpose()), part(part_way.linear() * T.linear().transpose());
  EXPECT_LT((full.axis() - part.axis()).norm(), 1e-9);
}

TEST(TurnToDown, APoseAlreadyDownOrWithAVerticalPinchingAxisIsLeftAsItIs) {
  const Eigen::Isometry3d down = test::top_down({1, 2, 3});
  EXPECT_TRUE(bin_picking::turned_toward_down(down, {0, 0, 0}, 0.5).isApprox(down, 0.0));
  const Eigen::Isometry3d sideways = tilted({1, 2, 3}, M_PI / 2);
  ASSERT_NEAR(std::abs(sideways.linear()(2, 0)), 1.0, 1e-12) << "pinching axis vertical";
  EXPECT_TRUE(bin_picking::turned_toward_down(sideways, {0, 0, 0}, 0.5).isApprox(sideways, 0.0));
}

// A 60 x 30 x 30 mm box on the ground, the grasp through its centre tilted about the gripper's third axis: the
// fingertips are 10 mm below the centre, 5 mm above the ground, and 25 mm to either side, so a tilt of 0.3 rad
// lowers one of them 7.4 mm, into the ground. The paper's evaluation says the ground blocks it; the planner for hold,
// raising off the ground left out, turns it straight down, finds its contacts again, and picks it; a tilt of 0.9 rad
// is more than a turn takes back. With raising on, the planner raises it first: it keeps its sampled orientation.
TEST(TurnToDown, TheGroundBlocksATiltedGraspOfABoxAndThePlannerPicksItTurnedStraightDown) {
  const test::BoxPart box({60, 30, 30});
  const geom::Part part = geom::make_part(box.mesh, "box");
  const core::GripperSpec gripper;  // 50 mm open, fingertips 10 mm past the grasp point
  const bin_picking::PileModel model(box.mesh, box.skeleton, Eigen::Vector3d::Zero());
  core::Pile pile;
  pile.poses = {test::on_ground(box)};
  const collide::SceneCollider scene(box.mesh, pile.poses, gripper);
  const bin_picking::PickSpec spec;
  const std::vector<Eigen::Isometry3d> grasps{pile.poses[0].inverse() * tilted({0, 0, 15}, 0.3),
                                              pile.poses[0].inverse() * tilted({0, 0, 15}, 0.9)};
  const bin_picking::GraspLoads loads = bin_picking::make_grasp_loads(part, gripper, core::Params{}.epsilon, spec, grasps);
  ASSERT_TRUE(loads.lines[0].valid && loads.lines[1].valid) << "both tilted grasps touch the box's sides";

  const bin_picking::PileRating paper = bin_picking::evaluate_pile(scene, pile, grasps, {});
  ASSERT_EQ(paper.all.size(), 1u);
  EXPECT_EQ(paper.all[0].blocked_by[0], collide::Blocker{collide::Blocker::Kind::kGround});
  EXPECT_EQ(paper.valid_options(), 0);

  bin_picking::EvaluateOptions turn_only = bin_picking::planned_for_hold({}, &loads);
  turn_only.raise_off_ground = false;
  const bin_picking::PileRating planned = bin_picking::evaluate_pile(scene, pile, grasps, turn_only);
  ASSERT_EQ(planned.valid_options(), 1);
  const bin_picking::CandidateRating& c = planned.ranked[0];
  EXPECT_EQ(c.free_grasps, std::vector<int>{0}) << "0.9 rad is more than kMostTurnToDown takes back";
  EXPECT_FALSE(c.is_raised(0));
  const bin_picking::PileRating raised = bin_picking::evaluate_pile(scene, pile, grasps, bin_picking::planned_for_hold({}, &loads));
  ASSERT_EQ(raised.valid_options(), 1);
  EXPECT_TRUE(raised.ranked[0].is_raised(0));
  ASSERT_TRUE(c.is_turned(0));
  const Eigen::Isometry3d world_T_gripper = pile.poses[0] * c.part_T_gripper(0, grasps);
  EXPECT_NEAR(tilt_of(world_T_gripper), 0.0, 1e-9);
  EXPECT_LT((world_T_gripper.translation() - Eigen::Vector3d(0, 0, 15)).norm(), 1e-6) << "turned about the pinching line";
  // its λ is that of its contacts where it is turned to: straight down through the centre of mass, the friction
  // cone's 2μF against the weight under lift
  const double lambda = loads.in_pile(loads.line_at(c.part_T_gripper(0, grasps)), pile.poses[0].linear()).lambda;
  EXPECT_DOUBLE_EQ(c.lambda_of(0), lambda);
  const double weight = loads.model.mass * (loads.model.gravity + loads.model.lift_acceleration);
  EXPECT_NEAR(lambda, 2.0 * spec.mu * spec.finger_force / weight, 1e-6 * lambda);
  const bin_picking::PickResult r = bin_picking::simulate_pick(model, pile, 0, world_T_gripper, gripper, spec);
  EXPECT_EQ(r.outcome, bin_picking::PickOutcome::kSuccess) << bin_picking::name(r.outcome);
  EXPECT_NEAR(r.grip_width, 30.0, 1.5);
}

// Turned grasps are the fallback: a part with a grasp free as sampled is picked as sampled, and an option of turned
// grasps ranks after every option of sampled ones, whatever its λ.
TEST(TurnToDown, APartWithAGraspFreeAsSampledIsNotTurnedAndTurnedOptionsRankLast) {
  const test::BoxPart box({60, 30, 30});
  const geom::Part part = geom::make_part(box.mesh, "box");
  const core::GripperSpec gripper;
  core::Pile pile;
  pile.poses = {test::on_ground(box)};
  const collide::SceneCollider scene(box.mesh, pile.poses, gripper);
  const std::vector<Eigen::Isometry3d> grasps{pile.poses[0].inverse() * tilted({0, 0, 15}, 0.3),
                                              pile.poses[0].inverse() * tilted({0, 0, 15}, 0.0)};
  const bin_picking::GraspLoads loads = bin_picking::make_grasp_loads(part, gripper, core::Params{}.epsilon, {}, grasps);
  const bin_picking::PileRating planned = bin_picking::evaluate_pile(scene, pile, grasps, bin_picking::planned_for_hold({}, &loads));
  ASSERT_EQ(planned.valid_options(), 1);
  EXPECT_EQ(planned.ranked[0].free_grasps, std::vector<int>{1});
  EXPECT_TRUE(planned.ranked[0].turned.empty());

  std::vector<bin_picking::CandidateRating> options(3);
  for (int k = 0; k < 3; ++k) options[k].part = k, options[k].free_grasps = {0}, options[k].lambda = 1.0 + k;
  options[2].turned = {{0, Eigen::Isometry3d::Identity()}};  // the largest λ, but turned
  bin_picking::rank_options(options, bin_picking::OptionOrder::kLoadResistance);
  EXPECT_EQ(options[0].part, 1);
  EXPECT_EQ(options[1].part, 0);
  EXPECT_EQ(options[2].part, 2);
}

// A 60 x 20 x 10 mm plate flat on the ground, gripped straight down through its centre: the fingertips reach 10 mm
// past the grasp point, 5 mm into the ground, so the paper's evaluation says the ground blocks every such grasp. The
// planner moves it back along its approach until the fingertips clear the ground by kRaiseClearance (6 mm, a whole
// number of kRaiseSteps): the pads (10 mm past the grasp point to 10 mm short of it) then press the plate's sides from
// 1 to 10 mm up, still through its centre of mass, so λ is the friction cone's 2μF against the weight, and Bullet
// picks it. A grasp that would need more than its pads' length is not raised.
TEST(TurnToDown, AFlatPartTheGroundBlocksIsPickedWithTheGraspRaisedOffTheGround) {
  const test::BoxPart plate({60, 20, 10});
  const geom::Part part = geom::make_part(plate.mesh, "plate");
  const core::GripperSpec gripper;
  const bin_picking::PileModel model(plate.mesh, plate.skeleton, Eigen::Vector3d::Zero());
  core::Pile pile;
  pile.poses = {test::on_ground(plate)};
  const collide::SceneCollider scene(plate.mesh, pile.poses, gripper);
  const Eigen::Isometry3d down = test::top_down({0, 0, 5});
  ASSERT_NEAR(scene.lowest_point(down), -5.0, 1e-9) << "the fingertips 10 mm below the grasp point";
  const std::vector<Eigen::Isometry3d> grasps{pile.poses[0].inverse() * down};
  const bin_picking::PickSpec spec;
  const bin_picking::GraspLoads loads = bin_picking::make_grasp_loads(part, gripper, core::Params{}.epsilon, spec, grasps);
  ASSERT_TRUE(loads.lines[0].valid);

  const bin_picking::PileRating paper = bin_picking::evaluate_pile(scene, pile, grasps, {});
  EXPECT_EQ(paper.all[0].blocked_by[0], collide::Blocker{collide::Blocker::Kind::kGround});
  EXPECT_EQ(paper.valid_options(), 0);

  const bin_picking::PileRating planned = bin_picking::evaluate_pile(scene, pile, grasps, bin_picking::planned_for_hold({}, &loads));
  ASSERT_EQ(planned.valid_options(), 1);
  const bin_picking::CandidateRating& c = planned.ranked[0];
  ASSERT_TRUE(c.is_raised(0));
  EXPECT_TRUE(c.is_turned(0)) << "a raised grasp is picked at its moved pose";
  const Eigen::Isometry3d world_T_gripper = pile.poses[0] * c.part_T_gripper(0, grasps);
  EXPECT_TRUE(world_T_gripper.linear().isApprox(down.linear(), 1e-12)) << "the same approach and pinching axis";
  EXPECT_NEAR(world_T_gripper.translation().z(), 5.0 + 6.0, 1e-9) << "moved back 6 mm along -a";
  EXPECT_NEAR(scene.lowest_point(world_T_gripper), bin_picking::kRaiseClearance, 1e-9);
  const double weight = loads.model.mass * (loads.model.gravity + loads.model.lift_acceleration);
  EXPECT_NEAR(c.lambda_of(0), 2.0 * spec.mu * spec.finger_force / weight, 1e-6 * c.lambda_of(0));
  const bin_picking::PickResult r = bin_picking::simulate_pick(model, pile, 0, world_T_gripper, gripper, spec);
  EXPECT_EQ(r.outcome, bin_picking::PickOutcome::kSuccess) << bin_picking::name(r.outcome);
  EXPECT_NEAR(r.grip_width, 20.0, 1.5);

  // a gripper whose pads are 4 mm long: the 6 mm raise would leave them above the plate, so it stays blocked
  core::GripperSpec short_pads = gripper;
  short_pads.pad_length = 4.0;
  const collide::SceneCollider short_scene(plate.mesh, pile.poses, short_pads);
  const bin_picking::GraspLoads short_loads = bin_picking::make_grasp_loads(part, short_pads, core::Params{}.epsilon, spec, grasps);
  const bin_picking::PileRating none =
      bin_picking::evaluate_pile(short_scene, pile, grasps, bin_picking::planned_for_hold({}, &short_loads));
  EXPECT_EQ(none.valid_options(), 0);
}
