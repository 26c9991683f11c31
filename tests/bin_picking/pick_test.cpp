// Simulated picks, analytic cases: a steel box held or slipping as 2μF compares with its weight, a long bar gripped
// far from its centre of mass turning out, an approach through a neighbour failing before any physics; and on the
// con-rod, planned picks holding when λ as the part lies is at least 1, and the fingers closing where the contacts are.
#include <gtest/gtest.h>

#include "pinch/bin_picking/grasp_loads.h"
#include "pinch/bin_picking/pick.h"
#include "pinch/bin_picking/turn_to_down.h"
#include "pinch/collide/scene_collider.h"
#include "pinch/describe/gripper_file.h"
#include "support/pick_parts.h"
#include "support/test_paths.h"
#include "pinch/bin_picking/clear.h"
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

TEST(Pick, OnTheConrodPlannedPicksHoldAsTheLoadMeasureSays) {
#if defined(PINCH_ADDRESS_SANITIZED) || defined(PINCH_THREAD_SANITIZED)
  // a statistic over tens of picks: 15 minutes under ASan, where the analytic cases above and the pick CLI test
  // already run every line of the pick; it runs in the suite's first (Release) stage
  GTEST_SKIP() << "statistical: run in the Release stage";
#endif
  // the CAD con-rod's grasps on two 25-part piles: every third free grasp of every option the planner for hold
  // leaves, up to 5 a pile of λ < 0.8 and 5 of λ ≥ 1, for the top 10 % by Q and for grasps of q = 0 (every 8th
  // feasible one: about as many)
  const ScoredConrod c;
  std::vector<Eigen::Isometry3d> top, zero;
  for (std::size_t i : grasp::top_by_quality(c.set, 10.0)) top.push_back(c.set.samples[i].pose);
  for (std::size_t i = 0, n = 0; i < c.set.samples.size(); ++i)
    if (c.set.samples[i].status == core::GraspStatus::kContacts && c.set.scores.q[i] == 0.0 && n++ % 8 == 0)
      zero.push_back(c.set.samples[i].pose);
  const bin_picking::PileModel model(c.part.solid(), c.skeleton, c.part.report.centre_of_mass);
  constexpr int kPiles = 2, kPicks = 5;  // a pile, a set and a verdict of λ
  int held[2][2] = {{0, 0}, {0, 0}}, tried[2][2] = {{0, 0}, {0, 0}};  // [q = 0 or top 10 %][λ as it lies < 0.8 or ≥ 1]
  for (int set = 0; set < 2; ++set) {
    const std::vector<Eigen::Isometry3d>& grasps = set ? top : zero;
    const bin_picking::GraspLoads loads = bin_picking::make_grasp_loads(c.part, c.gripper, c.params.epsilon, {}, grasps);
    for (unsigned seed = 1; seed <= kPiles; ++seed) {
      core::PileSpec spec;
      spec.seed = seed;
      const core::Pile pile = bin_picking::simulate_pile(model, spec);
      const collide::SceneCollider scene(c.part.mesh, pile.poses, c.gripper);
      int in_pile[2] = {0, 0};
      // as the planner for hold would pick them: buried parts and sideways approaches taken out
      for (const auto& option : bin_picking::evaluate_pile(scene, pile, grasps, bin_picking::planned_for_hold({}, &loads)).ranked)
        for (std::size_t k = 0; k < option.free_grasps.size(); k += 3) {
          const int g = option.free_grasps[k];
          // λ ≥ 1 against λ < 0.8: between the two a part held within the tolerances turns slowly, and holds or not
          const double lambda = option.lambda_of(g);
          const bool holds = lambda >= 1.0;
          if (in_pile[holds] == kPicks || (lambda >= 0.8 && !holds)) continue;
          held[set][holds] += bin_picking::simulate_pick(model, pile, option.part, pile.poses[option.part] * option.part_T_gripper(g, grasps),
                                                         c.gripper, {}).outcome == bin_picking::PickOutcome::kSuccess;
          ++tried[set][holds], ++in_pile[holds];
        }
    }
  }
  const auto rate = [&](int set) { return double(held[set][0] + held[set][1]) / (tried[set][0] + tried[set][1]); };
  const double below = double(held[0][0] + held[1][0]) / (tried[0][0] + tried[1][0]);
  const double above = double(held[0][1] + held[1][1]) / (tried[0][1] + tried[1][1]);
  std::printf("held: top 10 %% by Q %.2f, q = 0 %.2f; lambda < 0.8 %.2f of %d, lambda >= 1 %.2f of %d\n", rate(1), rate(0),
              below, tried[0][0] + tried[1][0], above, tried[0][1] + tried[1][1]);
  ASSERT_GE(tried[0][0] + tried[1][0], 5);
  ASSERT_GE(tried[0][1] + tried[1][1], 5);
  EXPECT_GT(above, below + 0.4) << "the load measure's verdict is the pick's";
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
  int turned = 0;
  for (std::size_t k = 0; k < planned.ranked.size(); ++k) {
    const bin_picking::CandidateRating& c = planned.ranked[k];
    SCOPED_TRACE("option " + std::to_string(k) + ", c.part " + std::to_string(c.part));
    EXPECT_FALSE(c.pinned);
    if (k > 0)
      EXPECT_LE(std::min(c.lambda, bin_picking::kLambdaEnough), std::min(planned.ranked[k - 1].lambda, bin_picking::kLambdaEnough));
    double largest = 0.0;
    ASSERT_EQ(c.free_lambda.size(), c.free_grasps.size());
    const Eigen::Matrix3d& R = pile.poses[c.part].linear();
    for (int g : c.free_grasps) {
      // a grasp free only turned toward straight down has the λ of its turned contacts, found again from the mesh
      const Eigen::Isometry3d at = c.part_T_gripper(g, grasps);
      const double lambda = (c.is_turned(g) ? loads.in_pile(loads.line_at(at), R) : loads.in_pile(g, R)).lambda;
      largest = std::max(largest, lambda);
      EXPECT_DOUBLE_EQ(c.lambda_of(g), lambda) << "grasp " << g;
      const double down = -(pile.poses[c.part] * at).linear().col(2).z();
      EXPECT_GE(down, std::cos(bin_picking::kPlanReachCone * M_PI / 180.0) - 1e-12);
      if (!c.is_turned(g)) continue;
      ++turned;
      if (c.is_raised(g)) {  // raised off the ground: the sampled orientation, moved back along -a by whole steps
        EXPECT_TRUE(at.linear().isApprox(grasps[g].linear(), 1e-12)) << "grasp " << g;
        const double back = (grasps[g].inverse() * at).translation().z();
        EXPECT_LT(back, 0.0);
        EXPECT_NEAR(back / bin_picking::kRaiseStep, std::round(back / bin_picking::kRaiseStep), 1e-6);
        EXPECT_GE(scene.lowest_point(pile.poses[c.part] * at), bin_picking::kRaiseClearance - 1e-9);
        continue;
      }
      EXPECT_LE(Eigen::AngleAxisd(at.linear() * grasps[g].linear().transpose()).angle(), bin_picking::kMostTurnToDown + 1e-9);
      EXPECT_GT(down, -(pile.poses[c.part] * grasps[g]).linear().col(2).z()) << "turned toward straight down";
    }
    EXPECT_DOUBLE_EQ(c.lambda, largest) << "its best grasp is its free grasp of largest lambda";
    EXPECT_DOUBLE_EQ(c.lambda_of(c.best), largest);
  }
  EXPECT_GT(turned, 0) << "some grasps the checks eliminate as sampled are free moved (turned or raised)";
  EXPECT_EQ(paper.ranked.front().lambda_of(paper.ranked.front().best), -1.0) << "no loads, no lambda";
  // the clearing's choice carries the λ it was chosen by (written on each attempt of a clearing file)
  std::vector<int> original(pile.poses.size());
  for (std::size_t i = 0; i < original.size(); ++i) original[i] = static_cast<int>(i);
  const bin_picking::PlannedPick next = bin_picking::first_untried(
      planned, original, {}, [&](const bin_picking::CandidateRating& o, int g) {
        return std::pair<int, Eigen::Isometry3d>{o.part, pile.poses[o.part] * o.part_T_gripper(g, grasps)};
      });
  EXPECT_EQ(next.part, planned.ranked.front().part);
  EXPECT_EQ(next.moved, planned.ranked.front().is_turned(planned.ranked.front().best));
  EXPECT_DOUBLE_EQ(next.lambda, planned.ranked.front().lambda);
}

// Each engine's fingers stop where the grasp's contacts are: the con-rod lying flat on the ground, gripped
// from above by the top grasps whose approach is within 20° of the part's -z, closes at the width its contacts span along the pinching
// axis. (Bullet's own box-against-hull test let a box finger sink about 5 mm into the con-rod's hulls: such a grasp
// closed at 12 mm on a 22 mm section.)
TEST(Pick, BothEnginesCloseOnTheConrodAtTheWidthItsContactsSpan) {
#if defined(PINCH_ADDRESS_SANITIZED) || defined(PINCH_THREAD_SANITIZED)
  GTEST_SKIP() << "run in the Release stage";  // the con-rod's generation and a dozen picks: minutes under ASan
#endif
  const ScoredConrod c;
  const bin_picking::PileModel model(c.part.solid(), c.skeleton, c.part.report.centre_of_mass);
  core::Pile pile;
  pile.poses = {Eigen::Isometry3d(Eigen::Translation3d(0, 0, 11))};  // its faces at z = ±11 mm in its frame
  int checked = 0;
  const auto ranked = core::top_by_quality(c.set, 100.0);
  for (std::size_t rank = 0; rank < ranked.size(); ++rank) {
    const std::size_t i = ranked[rank];
    const core::GraspSample& s = c.set.samples[i];
    if (s.pose.linear().col(2).dot(-Eigen::Vector3d::UnitZ()) < std::cos(0.35) || checked == 6) continue;
    double lo = 1e9, hi = -1e9;
    for (std::uint32_t k = s.contact_begin; k < s.contact_begin + s.contact_count; ++k) {
      const double x = (c.set.contacts[k].point - s.pose.translation()).dot(s.pose.linear().col(0));
      lo = std::min(lo, x), hi = std::max(hi, x);
    }
    for (const auto engine : {bin_picking::PickEngine::kBullet, bin_picking::PickEngine::kMujoco}) {
      bin_picking::PickSpec spec;
      spec.engine = engine;
      const auto r = bin_picking::simulate_pick(model, pile, 0, pile.poses[0] * s.pose, c.gripper, spec);
      SCOPED_TRACE("grasp " + std::to_string(rank) + (engine == bin_picking::PickEngine::kBullet ? " Bullet" : " MuJoCo"));
      EXPECT_NE(r.outcome, bin_picking::PickOutcome::kCollidedOnApproach);
      // MuJoCo's soft contacts give way under the pads' 40 N: it closes on the 30 mm box at 28.6 mm
      EXPECT_NEAR(r.grip_width, hi - lo, engine == bin_picking::PickEngine::kBullet ? 1.0 : 3.0) << name(r.outcome);
    }
    ++checked;
  }
  EXPECT_EQ(checked, 6);
}

// A steel pin of 21 g lying on its side, squeezed at 40 N: at Bullet's 1/240 s the grip force would move it 33 mm in
// one step, and it jittered between the pads until it was thrown out (an 18 mm screw of 38 g, likewise); cut into
// substeps of at most kMostStepTravel, it is held, as MuJoCo holds it.
TEST(Pick, ALightPinSqueezedAtFortyNewtonsIsHeldInBothEngines) {
  const double r = 6.0, h = 24.0;
  const core::Mesh pin = test::cylinder_mesh(r, h, 24);
  core::Skeleton skeleton;
  skeleton.nodes = {{0, 0, -0.4 * h}, {0, 0, 0.4 * h}};
  skeleton.segments = {{0, 1}};
  const bin_picking::PileModel model(pin, skeleton, Eigen::Vector3d::Zero());
  core::Pile pile;  // its axis along world x, a side face on the ground
  pile.poses = {Eigen::Translation3d(0, 0, r * std::cos(M_PI / 24)) * Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(M_PI / 24, Eigen::Vector3d::UnitZ())};
  core::GripperSpec gripper;
  gripper.insertion_depth = 3.0;  // the fingertips 3 mm above the ground
  for (const auto engine : {bin_picking::PickEngine::kBullet, bin_picking::PickEngine::kMujoco}) {
    bin_picking::PickSpec spec;
    spec.engine = engine;
    SCOPED_TRACE(engine == bin_picking::PickEngine::kBullet ? "bullet" : "mujoco");
    const auto res = bin_picking::simulate_pick(model, pile, 0, test::top_down(pile.poses[0].translation()), gripper, spec);
    EXPECT_NEAR(res.mass, 7850 * 12 * r * r * std::sin(M_PI / 12) * h * 1e-9, 1e-6 * res.mass) << "a 24-gon's area, 12 r² sin 15°";
    EXPECT_EQ(res.outcome, bin_picking::PickOutcome::kSuccess) << bin_picking::name(res.outcome);
    EXPECT_NEAR(res.lifted, spec.lift_height, 5.0);
    // MuJoCo's soft contacts let the pads sink 2 mm into a pin they press along a line
    if (engine == bin_picking::PickEngine::kBullet) EXPECT_NEAR(res.grip_width, 2 * r, 1.0) << "the pads stop on the pin's sides";
  }
}
