// The triangle clusters answer ball and plane queries exactly as a scan of every triangle does.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "pinch/geom/conrod.h"
#include "pinch/geom/cross_section.h"
#include "pinch/geom/triangle_index.h"
#include "pinch/geom/weld.h"

using namespace pinch;

namespace {
core::Mesh scanned_conrod() { return geom::weld(geom::make_scanned_conrod_mesh({}, {})).mesh; }
}  // namespace

TEST(TriangleIndex, BallQueriesAreTheFullScansAnswer) {
  const core::Mesh mesh = scanned_conrod();
  const geom::TriangleIndex index(mesh);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> x(-40, 40), y(-40, 150), z(-15, 15), r(0.5, 60);
  std::size_t kept = 0;
  for (int i = 0; i < 40; ++i) {
    const Eigen::Vector3d c(x(rng), y(rng), z(rng));
    const double radius = r(rng);
    const std::vector<int> scan = geom::triangles_near(mesh, c, radius);
    EXPECT_EQ(index.near_clusters(c, radius).triangles, scan);
    kept += scan.size();
  }
  EXPECT_GT(kept, 40 * 100u);  // the queries reach the part, not only empty space
}

TEST(TriangleIndex, EveryCutTriangleIsInTheCrossingClustersAndTheSectionIsTheSame) {
  const core::Mesh mesh = scanned_conrod();
  const geom::TriangleIndex index(mesh);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> y(0, 120), u(-1, 1);
  std::size_t offered = 0, near_total = 0;
  for (int i = 0; i < 60; ++i) {
    const Eigen::Vector3d o(0, y(rng), 0);
    const auto near = index.near_clusters(o, 45.0);
    Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();
    frame.linear() = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized().toRotationMatrix();
    frame.translation() = o;
    std::vector<int> cut, direct;
    geom::TriangleIndex::crossing(near, o, frame.linear().col(1), cut);
    index.near_crossing(o, 45.0, o, frame.linear().col(1), direct);
    EXPECT_EQ(direct, cut);
    std::vector<geom::SectionSegment> all, culled;
    geom::slice_plane(mesh, near.triangles, frame, all);
    geom::slice_plane(mesh, cut, frame, culled);
    ASSERT_EQ(all.size(), culled.size());
    ASSERT_GT(all.size(), 0u);
    for (std::size_t k = 0; k < all.size(); ++k) {
      EXPECT_EQ(all[k].triangle, culled[k].triangle);
      EXPECT_EQ(all[k].a, culled[k].a);
      EXPECT_EQ(all[k].b, culled[k].b);
    }
    offered += cut.size();
    near_total += near.triangles.size();
  }
  // the point of the clusters: a plane through a dense scan offers a small part of the region's triangles
  EXPECT_LT(offered, near_total / 4);
}

// A mesh whose triangles come in no spatial order (an exporter's, or a merge of pieces): the plane query still
// answers in ascending order, query after query, what a scan of every triangle would.
TEST(TriangleIndex, APlaneQueryOnShuffledTrianglesIsTheFullScansAnswer) {
  core::Mesh mesh = scanned_conrod();
  std::mt19937 rng(5);
  std::shuffle(mesh.triangles.begin(), mesh.triangles.end(), rng);
  const geom::TriangleIndex index(mesh);
  std::uniform_real_distribution<double> y(0, 120), u(-1, 1);
  for (int i = 0; i < 30; ++i) {
    const Eigen::Vector3d o(0, y(rng), 0);
    const Eigen::Vector3d n = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
    std::vector<int> direct, scan;
    index.near_crossing(o, 30.0, o, n, direct);
    for (int t : geom::triangles_near(mesh, o, 30.0)) {
      double lo = 1e300, hi = -1e300;
      for (int k = 0; k < 3; ++k) {
        const double s = (mesh.vertices[mesh.triangles[t][k]] - o).dot(n);
        lo = std::min(lo, s), hi = std::max(hi, s);
      }
      if (lo <= 0 && hi >= 0) scan.push_back(t);
    }
    EXPECT_TRUE(std::is_sorted(direct.begin(), direct.end()));
    EXPECT_EQ(std::adjacent_find(direct.begin(), direct.end()), direct.end());
    // every cut triangle is offered (the clusters may offer some more)
    EXPECT_TRUE(std::includes(direct.begin(), direct.end(), scan.begin(), scan.end()));
    EXPECT_GT(scan.size(), 0u);
  }
}
