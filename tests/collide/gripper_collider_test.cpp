// Collision of the open gripper with simple parts, where the answer is plain from the dimensions.
#include <gtest/gtest.h>

#include "pinch/collide/gripper_collider.h"
#include "support/test_paths.h"

using namespace pinch;

TEST(GripperCollider, YesAndNoCases) {
  const core::GripperSpec g;  // 50 mm opening, 8 mm fingers, 100 mm long, fingertips at z = +10
  auto at = [](double x, double y, double z) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation() = Eigen::Vector3d(x, y, z);
    return T;
  };
  // a 30 mm wide bar between the fingers: free
  const collide::GripperCollider bar(test::box_mesh({0, 0, 0}, {30, 10, 10}), g);
  EXPECT_FALSE(bar.collides(at(0, 0, 0)));
  // shifted by 12 mm along p: its side (at x = 27) passes through finger 2 (x in [25, 33])
  EXPECT_TRUE(bar.collides(at(-12, 0, 0)));
  // far away: free
  EXPECT_FALSE(bar.collides(at(0, 200, 0)));
  // moving the gripper 100 mm along its approach puts the bar inside the palm (z in [-120, -90] before the move)
  EXPECT_TRUE(bar.collides(at(0, 0, 100)));
  // a 60 mm bar cannot go between the fingers
  const collide::GripperCollider wide(test::box_mesh({0, 0, 0}, {60, 10, 10}), g);
  EXPECT_TRUE(wide.collides(at(0, 0, 0)));
  // turned 90 degrees about its approach axis, the fingers straddle the bar's 10 mm side instead
  Eigen::Isometry3d turned = at(0, 0, 0);
  turned.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  EXPECT_FALSE(wide.collides(turned));
  // ... unless the bar is long enough in y to reach the fingers at |y| >= 25
  const collide::GripperCollider cross(test::box_mesh({0, 0, 0}, {60, 52, 10}), g);
  EXPECT_TRUE(cross.collides(turned));
}
