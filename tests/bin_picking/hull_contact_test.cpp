// The Gauss-map-pruned separating-axis test against Bullet's own full test: the same verdict and the same least
// overlap on random hull pairs, and the analytic answer for two boxes.
#include <gtest/gtest.h>

#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <BulletCollision/CollisionShapes/btConvexPolyhedron.h>
#include <BulletCollision/NarrowPhaseCollision/btPolyhedralContactClipping.h>

#include <memory>
#include <cmath>
#include <cstdio>
#include <random>

#include "hull_contact.h"

using pinch::bin_picking::find_separating_axis;
using pinch::bin_picking::hull_features;

namespace {
struct NoContacts : btDiscreteCollisionDetectorInterface::Result {
  int added = 0;
  void setShapeIdentifiersA(int, int) override {}
  void setShapeIdentifiersB(int, int) override {}
  void addContactPoint(const btVector3&, const btVector3&, btScalar) override { ++added; }
};

std::unique_ptr<btConvexHullShape> hull_of(const std::vector<btVector3>& points) {
  auto hull = std::make_unique<btConvexHullShape>(&points[0].getX(), static_cast<int>(points.size()), sizeof(btVector3));
  hull->initializePolyhedralFeatures();
  return hull;
}

// the overlap of the two hulls along a world axis, as Bullet's TestSepAxis measures it
double overlap_along(const btConvexPolyhedron& a, const btConvexPolyhedron& b, const btTransform& ta, const btTransform& tb,
                     const btVector3& axis) {
  btScalar min_a, max_a, min_b, max_b;
  btVector3 w1, w2;
  a.project(ta, axis, min_a, max_a, w1, w2);
  b.project(tb, axis, min_b, max_b, w1, w2);
  return std::min(max_a - min_b, max_b - min_a);
}

std::unique_ptr<btConvexHullShape> box(double hx, double hy, double hz) {
  std::vector<btVector3> corners;
  for (int c = 0; c < 8; ++c) corners.emplace_back(c & 1 ? hx : -hx, c & 2 ? hy : -hy, c & 4 ? hz : -hz);
  return hull_of(corners);
}
}  // namespace

TEST(HullContact, TwoBoxesOverlapByTheirFaceDistance) {
  const auto a = box(1, 1, 1), b = box(1, 1, 1);
  const auto fa = hull_features(*a->getConvexPolyhedron()), fb = hull_features(*b->getConvexPolyhedron());
  ASSERT_TRUE(fa.valid);
  EXPECT_EQ(fa.vertices.size(), 8u);
  EXPECT_EQ(fa.normals.size(), 6u);
  EXPECT_EQ(fa.edges.size(), 12u);
  btTransform ta = btTransform::getIdentity(), tb = btTransform::getIdentity();
  tb.setOrigin(btVector3(1.8f, 0.3f, -0.2f));
  btVector3 axis;
  double depth = 0;
  ASSERT_TRUE(find_separating_axis(fa, fb, ta, tb, axis, depth, nullptr));
  EXPECT_NEAR(depth, 0.2, 1e-6);
  EXPECT_NEAR(axis.x(), -1.0, 1e-6) << "from B towards A";
  tb.setOrigin(btVector3(2.1f, 0, 0));
  EXPECT_FALSE(find_separating_axis(fa, fb, ta, tb, axis, depth, nullptr));
}

TEST(HullContact, CrossedEdgesGiveAnEdgeContact) {
  // A turned 45 degrees about y (its top is an edge along y at z = sqrt 2), B turned 45 degrees about x (its bottom is
  // an edge along x) and raised by h: the edges cross, and the least overlap is 2 sqrt 2 - h along z
  const auto a = box(1, 1, 1), b = box(1, 1, 1);
  const auto fa = hull_features(*a->getConvexPolyhedron()), fb = hull_features(*b->getConvexPolyhedron());
  btTransform ta = btTransform::getIdentity(), tb = btTransform::getIdentity();
  ta.setRotation(btQuaternion(btVector3(0, 1, 0), SIMD_PI / 4));
  tb.setRotation(btQuaternion(btVector3(1, 0, 0), SIMD_PI / 4));
  const double h = 2.7;
  tb.setOrigin(btVector3(0.1f, -0.2f, btScalar(h)));
  NoContacts contacts;
  btVector3 axis;
  double depth = 0;
  ASSERT_TRUE(find_separating_axis(fa, fb, ta, tb, axis, depth, &contacts));
  EXPECT_NEAR(depth, 2 * std::sqrt(2.0) - h, 1e-6);
  EXPECT_NEAR(std::abs(axis.z()), 1.0, 1e-6);
  EXPECT_EQ(contacts.added, 1) << "the least overlap is across the two edges";
  btVector3 bullet_axis;
  NoContacts bullet;
  ASSERT_TRUE(btPolyhedralContactClipping::findSeparatingAxis(*a->getConvexPolyhedron(), *b->getConvexPolyhedron(), ta, tb,
                                                              bullet_axis, bullet));
  EXPECT_NEAR(overlap_along(*a->getConvexPolyhedron(), *b->getConvexPolyhedron(), ta, tb, bullet_axis), depth, 1e-5);
  EXPECT_EQ(bullet.added, 1) << "and Bullet finds it so too";
}

TEST(HullContact, SameVerdictAndOverlapAsBulletOnRandomHulls) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  int overlapping = 0, separated = 0, edge_axes = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    // clouds of 8 to 40 points in boxes of different proportions: like the pile's convex pieces (in metres)
    auto cloud = [&] {
      std::vector<btVector3> points;
      const int n = 8 + static_cast<int>(rng() % 33);
      const double sx = 0.005 + 0.02 * (uni(rng) + 1), sy = 0.005 + 0.02 * (uni(rng) + 1), sz = 0.003 + 0.01 * (uni(rng) + 1);
      for (int k = 0; k < n; ++k) points.emplace_back(btScalar(sx * uni(rng)), btScalar(sy * uni(rng)), btScalar(sz * uni(rng)));
      return hull_of(points);
    };
    const auto a = cloud(), b = cloud();
    const auto fa = hull_features(*a->getConvexPolyhedron()), fb = hull_features(*b->getConvexPolyhedron());
    if (!fa.valid || !fb.valid) continue;
    auto pose = [&] {
      btTransform t;
      t.setRotation(btQuaternion(btScalar(gauss(rng)), btScalar(gauss(rng)), btScalar(gauss(rng)), btScalar(gauss(rng))).normalized());
      t.setOrigin(btVector3(btScalar(0.03 * uni(rng)), btScalar(0.03 * uni(rng)), btScalar(0.02 * uni(rng))));
      return t;
    };
    const btTransform ta = pose(), tb = pose();
    btVector3 axis, bullet_axis;
    double depth = 0;
    NoContacts ours, theirs;
    const bool found = find_separating_axis(fa, fb, ta, tb, axis, depth, &ours);
    // the remembered axis: once from nothing, again with what the first call left, and after a pose it separates
    Eigen::Vector3d last = Eigen::Vector3d::Zero();
    btVector3 axis2;
    double depth2 = -1;
    EXPECT_EQ(find_separating_axis(fa, fb, ta, tb, axis2, depth2, nullptr, &last), found);
    EXPECT_EQ(!last.isZero(), !found) << "an axis is remembered exactly when the pair is apart";
    EXPECT_EQ(find_separating_axis(fa, fb, ta, tb, axis2, depth2, nullptr, &last), found);
    if (found) EXPECT_DOUBLE_EQ(depth2, depth);
    btTransform far = tb;
    far.setOrigin(tb.getOrigin() + btVector3(1, 0, 0));
    EXPECT_FALSE(find_separating_axis(fa, fb, ta, far, axis2, depth2, nullptr, &last));
    EXPECT_EQ(find_separating_axis(fa, fb, ta, tb, axis2, depth2, nullptr, &last), found) << "a stale axis is only a first guess";
    if (found) EXPECT_DOUBLE_EQ(depth2, depth);
    const bool bullet_found = btPolyhedralContactClipping::findSeparatingAxis(*a->getConvexPolyhedron(), *b->getConvexPolyhedron(),
                                                                              ta, tb, bullet_axis, theirs);
    if (!bullet_found) {
      ++separated;
      EXPECT_FALSE(found && depth > 1e-6) << "trial " << trial << ": Bullet finds them apart, we overlap by " << depth;
      continue;
    }
    const double bullet_depth = overlap_along(*a->getConvexPolyhedron(), *b->getConvexPolyhedron(), ta, tb, bullet_axis);
    if (!found) {
      EXPECT_LT(bullet_depth, 1e-6) << "trial " << trial;
      continue;
    }
    ++overlapping;
    // with the last separating axis remembered, a pair that overlaps still gets the full answer
    edge_axes += ours.added;
    // Bullet works in single precision: 1e-6 m is a thousandth of a millimetre
    EXPECT_NEAR(depth, bullet_depth, 1e-6) << "trial " << trial;
    EXPECT_NEAR(overlap_along(*a->getConvexPolyhedron(), *b->getConvexPolyhedron(), ta, tb, axis), depth, 1e-6) << "trial " << trial;
  }
  EXPECT_GT(overlapping, 400);
  EXPECT_GT(separated, 200);
  EXPECT_GT(edge_axes, 20) << "edge-edge axes were the least overlap often enough to be tested";
  std::printf("%d overlapping, %d separated, %d edge-edge axes\n", overlapping, separated, edge_axes);
}
