// The box gripper's pile test (each box against a part's triangle tree) against FCL's box-against-BVH query, and
// the cases where the answer is plain from the dimensions.
#include <gtest/gtest.h>

#include <random>

#include "../../src/collide/part_bvh.h"
#include "pinch/collide/gripper_collider.h"
#include "pinch/collide/scene_collider.h"
#include "pinch/io/mesh_import.h"
#include "support/test_paths.h"

using namespace pinch;

namespace {
using Move = Eigen::Translation3d;
}  // namespace

TEST(SceneCollider, BoxGripperAgainstAPartsTrianglesAsTheDimensionsSay) {
  const core::GripperSpec g;  // 50 mm opening, 8 mm fingers, fingertips at z = +10, palm from z = -90 down
  const core::Mesh bar = test::box_mesh({0, 0, 0}, {30, 10, 10});
  const Eigen::Isometry3d lifted(Move(0, 0, 200));  // clear of the ground
  const collide::SceneCollider scene(bar, {lifted}, g);
  EXPECT_TRUE(scene.blocker(lifted * Move(0, 0, 0), -1).free());   // the bar between the fingers
  EXPECT_TRUE(scene.blocker(lifted * Move(0, 0, 0), 0).free());
  EXPECT_EQ(scene.blocker(lifted * Move(-12, 0, 0), -1), collide::Blocker::of_part(0));  // its side in finger 2
  EXPECT_TRUE(scene.blocker(lifted * Move(-12, 0, 0), 0).free());  // the grasped part is ignored
  EXPECT_EQ(scene.blocker(lifted * Move(0, 0, 100), -1), collide::Blocker::of_part(0));  // in the palm
  // finger 2's inner face (x = 25) moved to 0.1 mm short of the bar's side (x = 15), and to 0.1 mm into it
  EXPECT_TRUE(scene.blocker(lifted * Move(-(25 - 15) + 0.1, 0, 0), -1).free());
  EXPECT_FALSE(scene.blocker(lifted * Move(-(25 - 15) - 0.1, 0, 0), -1).free());
  // the lowest-numbered of two parts a finger meets
  const collide::SceneCollider two(bar, {Eigen::Isometry3d(Move(0, 0, 200)), Eigen::Isometry3d(Move(0, 0, 200.5))}, g);
  EXPECT_EQ(two.blocker(lifted * Move(-12, 0, 0), -1), collide::Blocker::of_part(0));
  EXPECT_EQ(two.blocker(lifted * Move(-12, 0, 0), 0), collide::Blocker::of_part(1));
}

TEST(SceneCollider, BoxGripperAgreesWithFclOnRandomPosesAboutTheConrod) {
  const core::Mesh part = io::import_mesh(test::source_path("assets/parts/conrod/conrod.stl"), io::Units::kMillimetre).mesh;
  const core::GripperSpec g;
  const Eigen::Isometry3d world_T_part = Move(0, 0, 300) * Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized());
  const collide::SceneCollider scene(part, {world_T_part}, g);
  const collide::GripperCollider fcl(part, g);
  const core::Bounds b = core::bounds(part);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0, 1);
  std::normal_distribution<double> n(0, 1);
  int hits = 0, agree = 0;
  const int draws = 20000;
  for (int i = 0; i < draws; ++i) {
    Eigen::Isometry3d part_T_gripper = Eigen::Isometry3d::Identity();
    for (int k = 0; k < 3; ++k) part_T_gripper.translation()[k] = b.min[k] - 40 + u(rng) * (b.max[k] - b.min[k] + 80);
    part_T_gripper.linear() = Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix();
    const bool ours = !scene.blocker(world_T_part * part_T_gripper, -1).free();
    hits += ours;
    agree += ours == fcl.collides(part_T_gripper);
  }
  EXPECT_EQ(agree, draws);
  // both answers are common, so the comparison can fail either way
  EXPECT_GT(hits, draws / 10);
  EXPECT_LT(hits, draws * 9 / 10);
}

TEST(SceneCollider, ClosingBlockerSeesAPartBetweenTheOpenFingers) {
  const core::GripperSpec g;  // fingers' inner faces at x = +-25, 16 mm wide (y), from z = +10 back to z = -90
  const core::Mesh cube = test::box_mesh({0, 0, 0}, {8, 8, 8});
  const Eigen::Isometry3d at(Move(0, 0, 200));
  const auto closing = [&](const Eigen::Isometry3d& neighbour) {
    const collide::SceneCollider scene(cube, {at, neighbour}, g);
    EXPECT_TRUE(scene.blocker(at, 0).free()) << "the open fingers are clear of both";
    return scene.closing_blocker(at, 0);
  };
  EXPECT_EQ(closing(at * Move(15, 0, 0)), collide::Blocker::of_part(1));   // beside the grasped cube, before finger 2
  EXPECT_EQ(closing(at * Move(-15, 0, -50)), collide::Blocker::of_part(1));  // between the plates, above the pads
  EXPECT_TRUE(closing(at * Move(15, 30, 0)).free());    // beside the fingers, not between them
  EXPECT_TRUE(closing(at * Move(0, 0, 20)).free());     // past the fingertips
  EXPECT_TRUE(closing(at * Move(40, 0, 0)).free());     // outside finger 2
  // the grasped part itself is not an obstacle, and without it ignored it is
  const collide::SceneCollider alone(cube, {at}, g);
  EXPECT_TRUE(alone.closing_blocker(at, 0).free());
  EXPECT_EQ(alone.closing_blocker(at, -1), collide::Blocker::of_part(0));
}

// FCL recomputes a model's local box over every vertex for each collision object made of it; a part's model keeps
// the box it was built with (a scan's million vertices for each of a pile's parts and probes otherwise)
TEST(SceneCollider, APartsModelKeepsItsLocalBoxAcrossCollisionObjects) {
  const core::Mesh box = test::box_mesh({0, 0, 0}, {20, 10, 4});
  const auto bvh = collide::make_part_bvh(box);
  EXPECT_TRUE(bvh->aabb_local.min_.isApprox(Eigen::Vector3d(-10, -5, -2)));
  EXPECT_TRUE(bvh->aabb_local.max_.isApprox(Eigen::Vector3d(10, 5, 2)));
  bvh->vertices[0] = fcl::Vector3d(100, 100, 100);  // not a move anything makes: it shows the box is not recomputed
  const fcl::CollisionObjectd object(bvh, Eigen::Isometry3d::Identity());
  EXPECT_TRUE(bvh->aabb_local.max_.isApprox(Eigen::Vector3d(10, 5, 2)));
  EXPECT_NEAR(object.getAABB().max_.x(), 10.0, 1e-12);
}

// A part's box in the pile comes from the hull of its vertices; a flat part has none (qhull refuses it) and keeps
// every vertex. Both agree with FCL's box-against-BVH answer at a turned pose: a box too small would miss hits.
TEST(SceneCollider, AFlatAndASolidPartAreFoundWhereverTheirBoxesReach) {
  core::Mesh flat;
  flat.vertices = {{-30, -20, 0}, {30, -20, 0}, {30, 20, 0}, {-30, 20, 0}};
  flat.triangles = {{0, 1, 2}, {0, 2, 3}};
  const core::Mesh sheet = flat, solid = test::box_mesh({0, 0, 0}, {60, 40, 6});
  const core::GripperSpec g;
  const Eigen::Isometry3d world_T_part = Move(10, -5, 400) * Eigen::AngleAxisd(0.9, Eigen::Vector3d(2, -1, 3).normalized());
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-1, 1);
  std::normal_distribution<double> n(0, 1);
  for (const core::Mesh* part : {&sheet, &solid}) {
    const collide::SceneCollider scene(*part, {world_T_part}, g);
    const collide::GripperCollider fcl(*part, g);
    int hits = 0;
    const int draws = 4000;
    for (int i = 0; i < draws; ++i) {
      Eigen::Isometry3d part_T_gripper(Move(70 * u(rng), 60 * u(rng), 60 * u(rng)));
      part_T_gripper.linear() = Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix();
      const bool ours = !scene.blocker(world_T_part * part_T_gripper, -1).free();
      ASSERT_EQ(ours, fcl.collides(part_T_gripper)) << "draw " << i;
      hits += ours;
    }
    EXPECT_GT(hits, draws / 10);
    EXPECT_LT(hits, draws * 9 / 10);
  }
}
