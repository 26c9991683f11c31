// Plane slicing and clipping on meshes with known sections, including open meshes.
#include <gtest/gtest.h>

#include "pinch/geom/cross_section.h"
#include "pinch/geom/inside.h"
#include "support/test_paths.h"

using namespace pinch;

TEST(CrossSection, BoxSectionIsItsRectangle) {
  const core::Mesh box = test::box_mesh({0, 0, 0}, {20, 40, 10});
  std::vector<int> all(box.triangles.size());
  for (int i = 0; i < static_cast<int>(all.size()); ++i) all[i] = i;
  std::vector<geom::SectionSegment> s;
  geom::slice_plane(box, all, Eigen::Isometry3d::Identity(), s);
  double perimeter = 0.0;
  for (const auto& seg : s) {
    perimeter += (seg.b - seg.a).norm();
    for (const auto& p : {seg.a, seg.b}) {
      EXPECT_LE(std::abs(p.x()), 10.0 + 1e-12);
      EXPECT_LE(std::abs(p.y()), 5.0 + 1e-12);
      EXPECT_TRUE(std::abs(std::abs(p.x()) - 10.0) < 1e-12 || std::abs(std::abs(p.y()) - 5.0) < 1e-12);
    }
  }
  EXPECT_NEAR(perimeter, 2 * (20 + 10), 1e-9);
}

TEST(CrossSection, OpenMeshStillSlices) {
  core::Mesh box = test::box_mesh({0, 0, 0}, {20, 40, 10});
  box.triangles.erase(box.triangles.begin());  // a hole in the bottom face
  std::vector<int> all(box.triangles.size());
  for (int i = 0; i < static_cast<int>(all.size()); ++i) all[i] = i;
  std::vector<geom::SectionSegment> s;
  geom::slice_plane(box, all, Eigen::Isometry3d::Identity(), s);
  double perimeter = 0.0;
  for (const auto& seg : s) perimeter += (seg.b - seg.a).norm();
  EXPECT_GT(perimeter, 40.0);
  EXPECT_LT(perimeter, 60.0);
}

TEST(CrossSection, ClipToBox) {
  Eigen::Vector2d a(-10, 0), b(10, 0);
  ASSERT_TRUE(geom::clip_to_box(a, b, -3, 4, -1, 1));
  EXPECT_DOUBLE_EQ(a.x(), -3);
  EXPECT_DOUBLE_EQ(b.x(), 4);
  Eigen::Vector2d c(-10, 5), d(10, 5);
  EXPECT_FALSE(geom::clip_to_box(c, d, -3, 4, -1, 1));
}

TEST(CrossSection, InsideTest) {
  const core::Mesh box = test::box_mesh({0, 0, 0}, {20, 40, 10});
  EXPECT_TRUE(geom::is_inside(box, {0, 0, 0}));
  EXPECT_TRUE(geom::is_inside(box, {9.9, 19.9, 4.9}));
  EXPECT_FALSE(geom::is_inside(box, {10.1, 0, 0}));
  EXPECT_FALSE(geom::is_inside(box, {0, 0, 50}));
}
