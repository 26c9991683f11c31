// MuJoCo's box-against-hull contacts (mujoco_box_hull.cpp): a pad flat on a piece touches it over the patch they
// share, pressed evenly; a tilted pad only where it is in; a pad apart from it not at all.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <sstream>
#include <string>

#include "mujoco_scene.h"

namespace {

// a 40 mm cube's hull (MuJoCo's mesh, in metres) centred at the origin, and a 20 x 16 x 4 mm pad whose bottom face
// lies `depth_mm` into the cube's top, its centre at x = `x_mm`, tilted `tilt_deg` about y
pinch::bin_picking::MujocoScene pad_on_cube(double x_mm, double depth_mm, double tilt_deg) {
  std::ostringstream x;
  x << "<mujoco><asset><mesh name=\"cube\" vertex=\"";
  for (int k = 0; k < 8; ++k) x << (k & 1 ? 0.02 : -0.02) << ' ' << (k & 2 ? 0.02 : -0.02) << ' ' << (k & 4 ? 0.02 : -0.02) << ' ';
  const double t = tilt_deg * M_PI / 180.0;
  const Eigen::Quaterniond q(Eigen::AngleAxisd(t, Eigen::Vector3d::UnitY()));
  x << "\"/></asset><worldbody><geom type=\"mesh\" mesh=\"cube\"/><body pos=\"" << x_mm * 1e-3 << " 0 "
    << (0.02 + 0.002 - depth_mm * 1e-3) << "\" quat=\"" << q.w() << ' ' << q.x() << ' ' << q.y() << ' ' << q.z()
    << "\"><freejoint/><geom type=\"box\" size=\"0.01 0.008 0.002\" condim=\"6\" friction=\"0.5 0.0001 0.008\"/>"
    << "</body></worldbody></mujoco>";
  pinch::bin_picking::MujocoScene c = pinch::bin_picking::load_scene(x.str(), {});
  mj_forward(c.model.get(), c.data.get());
  return c;
}

}  // namespace

TEST(MujocoBoxHull, APadOverhangingAPiecesEdgeTouchesItEvenlyOverThePatchTheyShare) {
  // the pad spans x in [10, 30] mm, the cube ends at 20: the patch is [10, 20] x [-8, 8], 0.1 mm deep
  const auto c = pad_on_cube(20.0, 0.1, 0.0);
  ASSERT_TRUE(c.data);
  ASSERT_EQ(c.data->ncon, 16) << "a 4 x 4 grid over the patch";
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  for (int i = 0; i < c.data->ncon; ++i) {
    const mjContact& k = c.data->contact[i];
    EXPECT_NEAR(k.dist, -1e-4, 1e-9);
    EXPECT_NEAR(std::abs(k.frame[2]), 1.0, 1e-12) << "the normal is the faces' normal";
    EXPECT_GE(k.pos[0], 0.010);
    EXPECT_LE(k.pos[0], 0.020);
    EXPECT_LE(std::abs(k.pos[1]), 0.008);
    centre += Eigen::Vector2d(k.pos[0], k.pos[1]) / c.data->ncon;
  }
  EXPECT_NEAR(centre.x(), 0.015, 1e-9);
  EXPECT_NEAR(centre.y(), 0.0, 1e-9);
  // pressed evenly, the patch resists turning about its centre by μN times the mean distance to its points: a
  // 10 x 16 mm rectangle's is 5.06 mm (its corners alone would make it 9.43)
  double mean = 0.0;
  for (int i = 0; i < c.data->ncon; ++i)
    mean += (Eigen::Vector2d(c.data->contact[i].pos[0], c.data->contact[i].pos[1]) - centre).norm() / c.data->ncon;
  EXPECT_NEAR(mean, 5.06e-3, 0.15e-3);
}

TEST(MujocoBoxHull, ATiltedPadTouchesOnlyWhereItIsInAndAPadApartNotAtAll) {
  // tilted 2° about y, 0.2 mm in at its centre: its bottom face is in from x = -5.7 mm to its rim at +10
  const auto tilted = pad_on_cube(0.0, 0.2, 2.0);
  ASSERT_TRUE(tilted.data);
  ASSERT_GE(tilted.data->ncon, 3);
  for (int i = 0; i < tilted.data->ncon; ++i) EXPECT_LT(tilted.data->contact[i].dist, 1e-9) << i;
  for (int i = 0; i < tilted.data->ncon; ++i) EXPECT_GT(tilted.data->contact[i].pos[0], -0.0058) << i;
  const auto apart = pad_on_cube(0.0, -1.0, 0.0);
  ASSERT_TRUE(apart.data);
  EXPECT_EQ(apart.data->ncon, 0);
}
