// Crossing shells united on import: an assembly's overlap counted once in the volume and the centre of mass,
// shells that only share a box kept as they were, and a group that crosses itself left and reported.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "pinch/geom/inside.h"
#include "pinch/geom/part.h"
#include "support/test_paths.h"

using namespace pinch;

namespace {
core::Mesh joined(core::Mesh a, const core::Mesh& b) {
  const int base = static_cast<int>(a.vertices.size());
  a.vertices.insert(a.vertices.end(), b.vertices.begin(), b.vertices.end());
  for (const auto& t : b.triangles) a.triangles.push_back(t + Eigen::Vector3i::Constant(base));
  return a;
}
core::Mesh turned(core::Mesh m) {
  for (auto& t : m.triangles) std::swap(t[1], t[2]);
  return m;
}
core::Mesh box(const Eigen::Vector3d& centre, double size) { return test::box_mesh(centre, Eigen::Vector3d::Constant(size)); }
}  // namespace

TEST(ShellUnion, TwoCrossingBoxesCountTheirOverlapOnce) {
  // [-5, 5]^3 and [0, 10]^3 share [0, 5]^3: 1000 + 1000 - 125; the centre of mass (0 + 5000 - 125 * 2.5) / 1875
  const core::Mesh m = joined(box({0, 0, 0}, 10), box({5, 5, 5}, 10));
  for (const core::Mesh& file : {m, turned(m)}) {
    const geom::Part p = geom::make_part(file, "boxes");
    EXPECT_EQ(p.repair.united_shells, 1);
    EXPECT_EQ(p.repair.crossing_shells_left, 0);
    EXPECT_EQ(p.repair.self_intersections, 0);
    EXPECT_TRUE(p.report.closed);
    EXPECT_EQ(p.report.shells, 1);
    EXPECT_NEAR(p.report.volume, 1875.0, 1e-9);
    EXPECT_NEAR((p.report.centre_of_mass - Eigen::Vector3d::Constant(2.5)).norm(), 0.0, 1e-9);
  }
  // the online verbs (no self-intersection count) load the same solid as generate does
  geom::RepairOptions online;
  online.count_self_intersections = false;
  const geom::Part p = geom::make_part(m, "boxes"), q = geom::make_part(m, "boxes", online);
  EXPECT_EQ(q.mesh.vertices, p.mesh.vertices);
  EXPECT_EQ(q.mesh.triangles, p.mesh.triangles);
}

TEST(ShellUnion, AShellInsideAnotherIsAbsorbedAndACavityIsKept) {
  const geom::Part inner = geom::make_part(joined(box({0, 0, 0}, 10), box({1, 1, 1}, 4)), "box in a box");
  EXPECT_EQ(inner.repair.united_shells, 1);
  EXPECT_NEAR(inner.report.volume, 1000.0, 1e-9);
  EXPECT_EQ(inner.mesh.triangles.size(), 12u);
  // a cavity is a shell wound inwards: a hollow box, not an overlap
  const core::Mesh hollow = joined(box({0, 0, 0}, 10), turned(box({1, 1, 1}, 4)));
  const geom::Part h = geom::make_part(hollow, "hollow box");
  EXPECT_EQ(h.repair.united_shells, 0);
  EXPECT_NEAR(h.report.volume, 1000.0 - 64.0, 1e-9);
  EXPECT_EQ(h.mesh.vertices, hollow.vertices);
  EXPECT_EQ(h.mesh.triangles, hollow.triangles);
}

TEST(ShellUnion, ShellsWhoseBoxesOverlapButNotTheirSolidsAreKeptAsTheyWere) {
  // a box and a tetrahedron in its box's corner region, beyond its diagonal face: the boxes overlap, the solids not
  core::Mesh tet;
  tet.vertices = {{20, 0, 0}, {0, 20, 0}, {0, 0, 20}, {20, 20, 20}};
  tet.triangles = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
  const core::Mesh m = joined(box({0, 0, 0}, 10), tet);
  const geom::Part p = geom::make_part(m, "apart");
  EXPECT_EQ(p.repair.united_shells, 0);
  EXPECT_NEAR(p.report.volume, 1000.0 + 8000.0 / 3.0, 1e-9);  // the tetrahedron's edge is 20 sqrt 2
  EXPECT_EQ(p.mesh.vertices, m.vertices);
  EXPECT_EQ(p.mesh.triangles, m.triangles);
}

TEST(ShellUnion, ATurnedBoxsUnionAgreesWithTheInsideTestAndDoesNotDependOnTheFilesOrder) {
  // a box turned 30 degrees about a skew axis through another's corner: no closed form, so the union's volume is
  // checked against a grid count of the winding inside test of the crossing pair
  core::Mesh b = box({4, 3, 2}, 10);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(M_PI / 6, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  for (auto& v : b.vertices) v = R * v;
  const core::Mesh a = box({0, 0, 0}, 10), ab = joined(a, b), ba = joined(b, a);
  const geom::Part p = geom::make_part(ab, "ab"), q = geom::make_part(ba, "ba");
  EXPECT_EQ(p.repair.united_shells, 1);
  EXPECT_NEAR(p.report.volume, q.report.volume, 1e-9);
  EXPECT_NEAR((p.report.centre_of_mass - q.report.centre_of_mass).norm(), 0.0, 1e-9);
  const int n = 48;
  const Eigen::Vector3d lo(-12, -12, -12);
  const double step = 24.0 / n;
  int inside = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) inside += geom::is_inside(ab, lo + step * Eigen::Vector3d(i + 0.5, j + 0.5, k + 0.5));
  const double grid_volume = inside * step * step * step;
  EXPECT_NEAR(p.report.volume, grid_volume, 0.02 * grid_volume);
  EXPECT_LT(p.report.volume, 1990.0);  // the sum, 2000, counts the overlap twice
}

TEST(ShellUnion, AGroupWithAShellThatCrossesItselfIsLeftAndReported) {
  // the second box's corner pushed through its opposite face: corefinement cannot take it, and says so
  core::Mesh folded = box({5, 5, 5}, 10);
  folded.vertices[7] = {-3, 6, 7};
  const core::Mesh m = joined(box({0, 0, 0}, 10), folded);
  const geom::Part p = geom::make_part(m, "folded");
  EXPECT_EQ(p.repair.united_shells, 0);
  EXPECT_EQ(p.repair.crossing_shells_left, 2);
  EXPECT_GT(p.repair.self_intersections, 0);
  EXPECT_EQ(p.mesh.triangles, m.triangles);
  bool said = false;
  for (const auto& w : p.warnings) said = said || w.find("counts twice") != std::string::npos;
  EXPECT_TRUE(said);
}

TEST(ShellUnion, ASmallPinThroughAPlateIsUnitedNotDroppedAsAStrayPiece) {
  // the pin is 4.5e-4 of the plate's volume, under the stray-piece share, but it crosses the plate: it stays and
  // is united (10 mm of it stand out on each side); a speck of the same size beside the plate is still dropped, and
  // so is one wholly inside it (the union would only absorb it)
  const core::Mesh plate = test::box_mesh({0, 0, 0}, {200, 200, 20});
  const core::Mesh pin = test::box_mesh({50, 50, 0}, {3, 3, 40});
  const core::Mesh speck = test::box_mesh({150, 0, 0}, {3, 3, 3}), inner = test::box_mesh({-50, -50, 0}, {3, 3, 3});
  const geom::Part p = geom::make_part(joined(joined(joined(plate, pin), speck), inner), "plate with a pin");
  EXPECT_EQ(p.repair.stray_pieces, 2);
  EXPECT_EQ(p.repair.united_shells, 1);
  EXPECT_EQ(p.report.shells, 1);
  EXPECT_NEAR(p.report.volume, 200.0 * 200.0 * 20.0 + 3.0 * 3.0 * 20.0, 1e-6);
  EXPECT_NEAR(p.report.bounds.size().z(), 40.0, 1e-9);
}
