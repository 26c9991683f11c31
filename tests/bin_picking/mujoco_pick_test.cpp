// The MuJoCo picks against the analytic cases the Bullet picks pass, and the load measure's verdict: a steel box
// held at μ 0.5, slipping below its weight over 2μ and holding above it; a long bar held near its centre of mass and
// turning out far from it, where λ's torsion binds; and one con-rod pile picked in both engines.
#include <gtest/gtest.h>

#include "pinch/describe/gripper_file.h"
#include "pinch/bin_picking/evaluate.h"
#include "pinch/bin_picking/grasp_loads.h"
#include "pinch/bin_picking/pick.h"
#include "pinch/collide/scene_collider.h"
#include "pinch/core/error.h"
#include "pinch/geom/part.h"
#include "pinch/grasp/generate.h"
#include "pinch/grasp/score.h"
#include "pinch/io/json_files.h"
#include "support/pick_parts.h"
#include "support/test_paths.h"

using namespace pinch;
using bin_picking::PickOutcome;

namespace {
using test::BoxPart;
using test::on_ground;
using test::top_down;
bin_picking::PickResult pick_box(const BoxPart& box, const Eigen::Vector3d& at, bin_picking::PickSpec spec) {
  spec.engine = bin_picking::PickEngine::kMujoco;
  const bin_picking::PileModel model(box.mesh, box.skeleton, Eigen::Vector3d::Zero());
  core::Pile pile;
  pile.poses = {on_ground(box)};
  return bin_picking::simulate_pick(model, pile, 0, top_down(at), core::GripperSpec{}, spec);
}
}  // namespace

TEST(MujocoPick, ABoxGraspedAcrossTwoFacesWithMuHalfIsLiftedAndHeld) {
  const BoxPart box({60, 30, 30});
  const auto r = pick_box(box, {0, 0, 15}, {});
  EXPECT_EQ(r.outcome, PickOutcome::kSuccess) << name(r.outcome) << " lifted " << r.lifted << " slip " << r.hold_slip;
  EXPECT_NEAR(r.lifted, 100.0, 5.0);
  EXPECT_LT(r.hold_slip, 1.0);
  // MuJoCo's soft contacts give way under 40 N: spread over the pads' patches, a fraction of a millimetre
  EXPECT_NEAR(r.grip_width, 30.0, 1.0);
}

TEST(MujocoPick, WithLittleFrictionTheBoxSlipsBelowItsWeightOverTwoMuAndHoldsAboveIt) {
  const BoxPart box({60, 30, 30});
  bin_picking::PickSpec spec;
  spec.mu = 0.05;
  const double threshold = 7850 * 60 * 30 * 30 * 1e-9 * 9.81 / (2 * spec.mu);
  spec.finger_force = 0.5 * threshold;
  const auto slips = pick_box(box, {0, 0, 15}, spec);
  EXPECT_EQ(slips.outcome, PickOutcome::kSlipped) << name(slips.outcome);
  spec.finger_force = 2.0 * threshold;
  const auto holds = pick_box(box, {0, 0, 15}, spec);
  EXPECT_EQ(holds.outcome, PickOutcome::kSuccess) << name(holds.outcome) << " slip " << holds.hold_slip;
}

TEST(MujocoPick, ALongBarGraspedFarFromItsCentreOfMassRotatesOut) {
  const BoxPart bar({240, 20, 20});
  const auto near = pick_box(bar, {0, 0, 10}, {});
  EXPECT_EQ(near.outcome, PickOutcome::kSuccess) << name(near.outcome);
  const auto far = pick_box(bar, {100, 0, 10}, {});
  EXPECT_EQ(far.outcome, PickOutcome::kRotatedOut) << name(far.outcome);
}

TEST(MujocoPick, AConrodPileIsPickedInBothEnginesAndMujocoRepeatsItself) {
#if defined(PINCH_ADDRESS_SANITIZED) || defined(PINCH_THREAD_SANITIZED)
  // a minute under ASan, where the analytic cases above run every line of the MuJoCo pick
  GTEST_SKIP() << "run in the Release stage";
#endif
  const geom::Part part = geom::load_part(test::source_path("assets/parts/conrod/conrod.stl"), io::Units::kMillimetre);
  const core::Skeleton skeleton = io::read_skeleton(test::source_path("assets/parts/conrod/skeleton.json"));
  const core::GripperSpec gripper = describe::read_gripper_file(test::source_path("assets/grippers/parallel_jaw_50.json"));
  core::GraspSet set = grasp::generate_grasps(part, skeleton, gripper, core::Params{});
  grasp::score_grasps(set, core::Params{});
  std::vector<Eigen::Isometry3d> top;
  for (std::size_t i : core::top_by_quality(set, 10.0)) top.push_back(set.samples[i].pose);
  const bin_picking::PileModel model(part.solid(), skeleton, part.report.centre_of_mass);
  const core::Pile pile = bin_picking::simulate_pile(model, core::PileSpec{});
  const collide::SceneCollider scene(part.mesh, pile.poses, gripper);
  const auto rating = bin_picking::evaluate_pile(scene, pile, top);
  ASSERT_GE(rating.ranked.size(), 4u);
  bin_picking::PickSpec bullet, mujoco;
  mujoco.engine = bin_picking::PickEngine::kMujoco;
  int held[2] = {0, 0}, agree = 0, picks = 0;
  for (std::size_t k = 0; k < rating.ranked.size() && k < 6; ++k) {
    const auto& o = rating.ranked[k];
    const Eigen::Isometry3d at = pile.poses[o.part] * top[o.best];
    const auto b = bin_picking::simulate_pick(model, pile, o.part, at, gripper, bullet);
    const auto m = bin_picking::simulate_pick(model, pile, o.part, at, gripper, mujoco);
    const auto again = bin_picking::simulate_pick(model, pile, o.part, at, gripper, mujoco);
    EXPECT_EQ(m.outcome, again.outcome);
    EXPECT_EQ(m.hold_slip, again.hold_slip) << "MuJoCo is deterministic";
    EXPECT_GT(m.mass, 0.4);
    held[0] += b.outcome == PickOutcome::kSuccess;
    held[1] += m.outcome == PickOutcome::kSuccess;
    agree += (b.outcome == PickOutcome::kSuccess) == (m.outcome == PickOutcome::kSuccess);
    ++picks;
  }
  std::printf("%d picks: Bullet held %d, MuJoCo %d, agreeing on %d\n", picks, held[0], held[1], agree);
  EXPECT_GT(held[1], 0);
}
