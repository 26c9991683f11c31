// Mass properties and topology against closed-form values, and the fallbacks for open or inside-out meshes.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "pinch/geom/mesh_report.h"
#include "pinch/geom/part.h"
#include "pinch/geom/weld.h"
#include "support/test_paths.h"

using namespace pinch;

TEST(MeshReport, BoxMassProperties) {
  const auto r = geom::analyse_mesh(test::box_mesh({1, 2, 3}, {20, 40, 10}));
  EXPECT_TRUE(r.closed);
  EXPECT_EQ(r.shells, 1);
  EXPECT_NEAR(r.volume, 8000.0, 1e-9);
  EXPECT_NEAR(r.surface_area, 2 * (800 + 200 + 400), 1e-9);
  EXPECT_NEAR((r.centre_of_mass - Eigen::Vector3d(1, 2, 3)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(r.max_radius, std::sqrt(10 * 10 + 20 * 20 + 5 * 5), 1e-12);
  EXPECT_EQ(r.mass_method, "solid");
}

TEST(MeshReport, CylinderVolumeConvergesToPiR2H) {
  const auto r = geom::analyse_mesh(test::cylinder_mesh(10, 30, 256));
  EXPECT_TRUE(r.closed);
  EXPECT_NEAR(r.volume, M_PI * 100 * 30, M_PI * 100 * 30 * 1e-3);
}

TEST(MeshReport, OpenMeshIsReportedWithAFallback) {
  core::Mesh box = test::box_mesh({0, 0, 0}, {20, 20, 20});
  box.triangles.pop_back();
  const auto r = geom::analyse_mesh(box);
  EXPECT_FALSE(r.closed);
  EXPECT_EQ(r.boundary_edges, 3);
  ASSERT_FALSE(r.warnings.empty());
  EXPECT_NE(r.warnings[0].find("3 boundary"), std::string::npos);
  EXPECT_EQ(r.mass_method, "solid-approx");
}

TEST(MeshReport, TwoShellsAndInsideOut) {
  core::Mesh two = test::box_mesh({0, 0, 0}, {10, 10, 10});
  const core::Mesh b = test::box_mesh({50, 0, 0}, {10, 10, 10});
  const int base = static_cast<int>(two.vertices.size());
  two.vertices.insert(two.vertices.end(), b.vertices.begin(), b.vertices.end());
  for (auto t : b.triangles) two.triangles.push_back(t + Eigen::Vector3i::Constant(base));
  EXPECT_EQ(geom::analyse_mesh(two).shells, 2);

  core::Mesh flipped = test::box_mesh({0, 0, 0}, {10, 10, 10});
  for (auto& t : flipped.triangles) std::swap(t[1], t[2]);
  const geom::Part p = geom::make_part(flipped, "flipped");
  EXPECT_TRUE(p.report.closed);
  EXPECT_NEAR(p.report.volume, 1000.0, 1e-9);
  EXPECT_GT(core::face_normal(p.mesh, 0).dot(core::face_normal(test::box_mesh({0, 0, 0}, {10, 10, 10}), 0)), 0.99);
}

TEST(Weld, MergesNearDuplicatesAndDropsCollapsedTriangles) {
  core::Mesh soup;  // every triangle with its own three vertices, as STL stores them
  const core::Mesh box = test::box_mesh({0, 0, 0}, {10, 10, 10});
  for (const auto& t : box.triangles) {
    const int base = static_cast<int>(soup.vertices.size());
    for (int k = 0; k < 3; ++k) soup.vertices.push_back(box.vertices[t[k]] + Eigen::Vector3d::Constant(1e-9 * k));
    soup.triangles.emplace_back(base, base + 1, base + 2);
  }
  const auto w = geom::weld(soup);
  EXPECT_EQ(w.mesh.vertices.size(), 8u);
  EXPECT_EQ(w.mesh.triangles.size(), 12u);
  EXPECT_TRUE(geom::analyse_mesh(w.mesh).closed);
}

// Wherever a vertex falls against the weld's grid, a copy within the tolerance joins it and one beyond does not:
// 2,000 points spread over many cells, each with a copy 0.9 tolerances off along a random direction and one 1.1 off
TEST(Weld, ACopyJoinsWithinTheToleranceWhereverItFallsOnTheGrid) {
  core::Mesh soup;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double diagonal = std::sqrt(3.0) * 200, tol = 1e-3;  // points in a 200 mm cube; tolerance 1e-3 mm
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 2000; ++i) points.push_back(100.0 * Eigen::Vector3d(u(rng), u(rng), u(rng)));
  points.push_back(Eigen::Vector3d::Constant(-100)), points.push_back(Eigen::Vector3d::Constant(100));  // the diagonal
  for (const auto& p : points) {
    const Eigen::Vector3d d = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
    const int base = static_cast<int>(soup.vertices.size());
    soup.vertices.insert(soup.vertices.end(), {p, p + 0.9 * tol * d, p - 1.1 * tol * d});
    soup.triangles.emplace_back(base, base + 1, base + 2);
  }
  const auto w = geom::weld(soup, tol / diagonal);
  EXPECT_EQ(w.merged_vertices, static_cast<int>(points.size()));  // every 0.9 copy, no 1.1 copy
  EXPECT_EQ(w.mesh.vertices.size(), 2 * points.size());
  EXPECT_EQ(w.degenerate_triangles, static_cast<int>(points.size()));
}
