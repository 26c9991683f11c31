// Cross-sections and ε-band contacts on a box and a cylinder, against answers worked out by hand; the band query on a scan.
#include <gtest/gtest.h>

#include <random>

#include "pinch/geom/conrod.h"
#include "pinch/geom/cross_section.h"
#include "pinch/geom/triangle_index.h"
#include "pinch/geom/weld.h"
#include "pinch/grasp/contacts.h"
#include "support/test_paths.h"

using namespace pinch;

namespace {
core::GraspStatus contacts_at(const core::Mesh& m, const Eigen::Isometry3d& pose, double eps, std::vector<core::Contact>& out,
                              const core::GripperSpec& g = {}) {
  std::vector<int> all(m.triangles.size());
  for (int i = 0; i < static_cast<int>(all.size()); ++i) all[i] = i;
  std::vector<geom::SectionSegment> section;
  geom::slice_plane(m, all, pose, section);
  return grasp::find_contacts(section, m, pose, core::grasp_region(g), eps, out);
}
}  // namespace

TEST(Contacts, BoxGivesTheFourCornersOfItsSides) {
  // 20 x 40 x 10 box; gripper at the origin pinching along x, approaching along z: the section is the
  // rectangle x in [-10, 10], z in [-5, 5]; top and bottom face neither finger, so each finger gets its side's ends
  const core::Mesh box = test::box_mesh({0, 0, 0}, {20, 40, 10});
  for (double eps : {0.0, 3.0, 25.0}) {
    std::vector<core::Contact> c;
    ASSERT_EQ(contacts_at(box, Eigen::Isometry3d::Identity(), eps, c), core::GraspStatus::kContacts);
    ASSERT_EQ(c.size(), 4u) << "eps " << eps;
    for (const auto& k : c) {
      const double side = k.finger == 1 ? -1.0 : 1.0;
      EXPECT_NEAR(k.point.x(), 10.0 * side, 1e-12);
      EXPECT_NEAR(std::abs(k.point.z()), 5.0, 1e-12);
      EXPECT_NEAR(k.point.y(), 0.0, 1e-12);
      EXPECT_NEAR((k.normal - Eigen::Vector3d(-side, 0, 0)).norm(), 0.0, 1e-12) << "normal points into the part";
    }
  }
}

TEST(Contacts, ContactsMoveRigidlyWithPartAndGripper) {
  const core::Mesh box = test::box_mesh({0, 0, 0}, {20, 40, 10});
  Eigen::Isometry3d M = Eigen::Isometry3d::Identity();
  M.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  M.translation() = Eigen::Vector3d(5, -7, 11);
  core::Mesh moved = box;
  for (auto& v : moved.vertices) v = M * v;
  const Eigen::Isometry3d pose(Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitY()));
  std::vector<core::Contact> a, b;
  ASSERT_EQ(contacts_at(box, pose, 3.0, a), core::GraspStatus::kContacts);
  ASSERT_EQ(contacts_at(moved, M * pose, 3.0, b), core::GraspStatus::kContacts);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_NEAR((M * a[i].point - b[i].point).norm(), 0.0, 1e-9);
    EXPECT_NEAR((M.linear() * a[i].normal - b[i].normal).norm(), 0.0, 1e-9);
  }
}

TEST(Contacts, CylinderBandHoldsTheArcWithinEpsilonOfTheExtremum) {
  // a 64-gon cylinder of radius 10 along z, cut across its axis: the plane y_G = 0 is z = 0
  const int n = 64;
  const double r = 10.0, eps = 3.0;
  const core::Mesh cyl = test::cylinder_mesh(r, 30.0, n);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear().col(0) = Eigen::Vector3d(1, 0, 0);   // p
  pose.linear().col(1) = Eigen::Vector3d(0, 0, 1);   // y = a x p
  pose.linear().col(2) = Eigen::Vector3d(0, -1, 0);  // a
  std::vector<core::Contact> c;
  ASSERT_EQ(contacts_at(cyl, pose, eps, c), core::GraspStatus::kContacts);
  // band |x| >= r - eps spans |angle| <= acos(0.7) = 45.57 deg: 16 whole edges of 5.625 deg and two partial ones per
  // finger, each piece giving its two end points with its own normal
  const double limit = std::acos(1.0 - eps / r);
  int pieces = 0;
  for (int i = 0; i < n; ++i) {
    const double a0 = 2 * M_PI * i / n, a1 = 2 * M_PI * (i + 1) / n;
    auto ang = [](double a) { return std::abs(std::remainder(a, 2 * M_PI)); };
    if (ang(a0) < limit || ang(a1) < limit) ++pieces;
  }
  EXPECT_EQ(pieces, 18);
  EXPECT_EQ(c.size(), static_cast<std::size_t>(2 * 2 * pieces));
  for (const auto& k : c) {
    const double side = k.finger == 1 ? -1.0 : 1.0;
    EXPECT_GE(side * k.point.x(), r - eps - 1e-9);
    EXPECT_LE(k.point.head<2>().norm(), r + 1e-9);
    EXPECT_NEAR(k.point.z(), 0.0, 1e-12);
    EXPECT_NEAR(k.normal.norm(), 1.0, 1e-12);
    EXPECT_GT(-side * k.normal.x(), 0.6) << "inward normal faces the finger";
  }
}

TEST(Contacts, AScanFineBandKeepsTheEndsOfEveryFacet) {
  // a 2000-gon cylinder: some 500 band points a finger, each facet its own normal (a scan's band), which the normal
  // grid groups; the count is still two end points per facet within ε, as on the 64-gon
  const int n = 2000;
  const double r = 10.0, eps = 3.0;
  const core::Mesh cyl = test::cylinder_mesh(r, 30.0, n);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear().col(0) = Eigen::Vector3d(1, 0, 0);
  pose.linear().col(1) = Eigen::Vector3d(0, 0, 1);
  pose.linear().col(2) = Eigen::Vector3d(0, -1, 0);
  std::vector<core::Contact> c;
  ASSERT_EQ(contacts_at(cyl, pose, eps, c), core::GraspStatus::kContacts);
  const double limit = std::acos(1.0 - eps / r);
  int pieces = 0;
  for (int i = 0; i < n; ++i) {
    auto ang = [](double a) { return std::abs(std::remainder(a, 2 * M_PI)); };
    if (ang(2 * M_PI * i / n) < limit || ang(2 * M_PI * (i + 1) / n) < limit) ++pieces;
  }
  EXPECT_GT(pieces, 500);
  EXPECT_EQ(c.size(), static_cast<std::size_t>(2 * 2 * pieces));
  for (std::size_t i = 0; i < c.size(); ++i)
    for (std::size_t j = i + 1; j < c.size(); ++j)
      ASSERT_FALSE(c[i].normal.dot(c[j].normal) > 1.0 - 1e-9 && (c[i].point - c[j].point).norm() < 1e-9)
          << "a point given twice for one normal";
}

TEST(Contacts, StatusesForEmptyTooWideAndOneSided) {
  std::vector<core::Contact> c;
  const core::Mesh far_box = test::box_mesh({0, 0, 100}, {10, 10, 10});
  EXPECT_EQ(contacts_at(far_box, Eigen::Isometry3d::Identity(), 3.0, c), core::GraspStatus::kEmpty);
  const core::Mesh wide = test::box_mesh({0, 0, 0}, {80, 10, 10});  // wider than the 50 mm opening
  EXPECT_EQ(contacts_at(wide, Eigen::Isometry3d::Identity(), 3.0, c), core::GraspStatus::kTooWide);
  // an open sheet (two triangles in the plane x = 0, wound so its normal is +x): both bands hold it, but its inward
  // normal -x faces finger 2 only
  core::Mesh sheet;
  sheet.vertices = {{0, -5, -5}, {0, 5, -5}, {0, 5, 5}, {0, -5, 5}};
  sheet.triangles = {{0, 1, 2}, {0, 2, 3}};
  EXPECT_EQ(contacts_at(sheet, Eigen::Isometry3d::Identity(), 3.0, c), core::GraspStatus::kOneSided);
  // a plate 80 long seen end-on with a 100 mm opening: its two ends face the fingers
  const core::Mesh plate = test::box_mesh({0, 0, 0}, {80, 10, 2});
  core::GripperSpec g;
  g.max_opening = 100;
  g.palm_width = 130;
  c.clear();
  EXPECT_EQ(contacts_at(plate, Eigen::Isometry3d::Identity(), 3.0, c, g), core::GraspStatus::kContacts);
  EXPECT_EQ(c.size(), 4u);
}

// contacts_at offers find_contacts only the triangles whose clusters reach Psi_g's band; on a dense scan at random
// poses it finds the contacts (and the status) that the section of every triangle in Psi_g's ball gives.
TEST(Contacts, TheBandQueryOnAScanFindsWhatTheBallsSectionGives) {
  const core::Mesh mesh = geom::weld(geom::make_scanned_conrod_mesh({}, {})).mesh;
  const geom::TriangleIndex index(mesh);
  const core::GripperSpec g;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> y(-10, 150), u(-1, 1), x(-8, 8);
  int with_contacts = 0;
  for (int i = 0; i < 150; ++i) {
    Eigen::Isometry3d pose(Eigen::Translation3d(x(rng), y(rng), x(rng)));
    pose.linear() = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized().toRotationMatrix();
    std::vector<core::Contact> whole, banded;
    std::vector<geom::SectionSegment> scratch;
    geom::slice_plane(mesh, geom::triangles_near(mesh, pose.translation(), core::grasp_region_radius(g) + 1e-6), pose, scratch);
    const core::GraspStatus a = grasp::find_contacts(scratch, mesh, pose, core::grasp_region(g), 3.0, whole);
    ASSERT_EQ(grasp::contacts_at(index, g, pose, 3.0, scratch, banded), a) << "pose " << i;
    ASSERT_EQ(banded.size(), whole.size()) << "pose " << i;
    for (std::size_t k = 0; k < whole.size(); ++k) {
      EXPECT_EQ(banded[k].point, whole[k].point);
      EXPECT_EQ(banded[k].normal, whole[k].normal);
      EXPECT_EQ(banded[k].finger, whole[k].finger);
    }
    with_contacts += a == core::GraspStatus::kContacts;
  }
  EXPECT_GT(with_contacts, 20);  // the poses reach the part, and some are not
  EXPECT_LT(with_contacts, 140);
}
