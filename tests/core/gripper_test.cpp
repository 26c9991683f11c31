// The open gripper's solids and grasp region sit where the gripper frame says.
#include <gtest/gtest.h>

#include "pinch/core/gripper.h"

using namespace pinch::core;

TEST(Gripper, SolidsFrameTheOpening) {
  GripperSpec g;  // defaults: 50 opening, 100 fingers, 8 thick, insertion 10
  const auto s = open_gripper_solids(g);
  // inner faces of the fingers at -25 and +25
  EXPECT_DOUBLE_EQ(s[0].centre.x() + s[0].half_extent.x(), -25.0);
  EXPECT_DOUBLE_EQ(s[1].centre.x() - s[1].half_extent.x(), 25.0);
  // fingertips at z = insertion depth, palm right behind the finger roots
  EXPECT_DOUBLE_EQ(s[0].centre.z() + s[0].half_extent.z(), 10.0);
  EXPECT_DOUBLE_EQ(s[2].centre.z() + s[2].half_extent.z(), 10.0 - g.finger_length);
  const GraspRegion r = grasp_region(g);
  EXPECT_DOUBLE_EQ(r.x_min, -25.0);
  EXPECT_DOUBLE_EQ(r.z_max, 10.0);
  EXPECT_DOUBLE_EQ(r.z_min, -10.0);
  EXPECT_NEAR(grasp_region_radius(g), std::hypot(25.0, 10.0), 1e-12);
}
