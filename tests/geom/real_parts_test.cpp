// Every third-party mesh in ../shared/parts/real/ loads with the units and topology SOURCES.md states.
#include <gtest/gtest.h>

#include <filesystem>

#include "pinch/geom/part.h"
#include "support/test_paths.h"

using namespace pinch;

namespace {
struct Expected {
  const char* file;
  io::Units units;
  int triangles;
  bool closed;
  double largest_extent_mm;
};
const Expected kParts[] = {
    // SOURCES.md: 244 triangles in 2 shells, 6 boundary edges where the beam butts into the eye; repair fills that
    // hole (4 faces) and unites the beam with the eye it runs into (298 triangles)
    {"conrod_ariac.stl", io::Units::kMillimetre, 298, true, 161.5},
    {"regulator_ariac.stl", io::Units::kMetre, 528, true, 115.0},
    {"bolt_m12_factory.obj", io::Units::kMetre, 23506, true, 32.0},
    {"gear_small_factory.obj", io::Units::kMetre, 20524, true, 22.0},
    {"bracket_wrs.stl", io::Units::kMetre, 960, true, 180.0},
    {"housing_cap_wrs.stl", io::Units::kMetre, 724, true, 53.2},
    {"shaft_d_wrs.stl", io::Units::kMetre, 124, true, 65.0},
    {"plate_featuretype_trimesh.stl", io::Units::kInch, 3476, true, 127.0},
};
}  // namespace

TEST(RealParts, LoadWithTheRightUnitsOrAClearWarning) {
  if (!std::filesystem::exists(test::shared_path("parts/real/SOURCES.md"))) GTEST_SKIP() << "../shared/parts/real/ not present";
  for (const auto& e : kParts) {
    SCOPED_TRACE(e.file);
    const geom::Part p = geom::load_part(test::shared_path(std::string("parts/real/") + e.file), io::Units::kAuto);
    EXPECT_EQ(p.units, e.units);
    EXPECT_TRUE(p.units_guessed);
    EXPECT_EQ(p.report.triangles, e.triangles);
    EXPECT_EQ(p.report.closed, e.closed);
    EXPECT_NEAR(p.report.bounds.size().maxCoeff(), e.largest_extent_mm, 0.01 * e.largest_extent_mm);
    EXPECT_GT(p.report.volume, 0.0);
    EXPECT_GT(p.report.max_radius, 0.0);
    bool says_units = false, says_open = false;
    for (const auto& w : p.warnings) {
      says_units |= w.find("units guessed as") != std::string::npos;
      says_open |= w.find("open or non-manifold") != std::string::npos;
    }
    EXPECT_TRUE(says_units);
    EXPECT_EQ(says_open, !e.closed);
    if (!e.closed) EXPECT_NE(p.report.mass_method, "solid");
    // as they come (--no-repair), the ARIAC con-rod is open, as SOURCES.md says
    geom::LoadOptions raw;
    raw.repair.repair = false;
    const geom::Part q = geom::load_part(test::shared_path(std::string("parts/real/") + e.file), raw);
    EXPECT_EQ(q.report.closed, std::string(e.file) != "conrod_ariac.stl");
    if (std::string(e.file) == "conrod_ariac.stl") {
      EXPECT_EQ(q.report.boundary_edges, 6);
      EXPECT_EQ(p.repair.holes_filled, 1);
      EXPECT_EQ(p.repair.fill_faces, 4);
      EXPECT_EQ(q.report.shells, 2);
      EXPECT_EQ(p.repair.united_shells, 1);
      EXPECT_EQ(p.report.shells, 1);
      EXPECT_EQ(p.repair.self_intersections, 0);
      EXPECT_NEAR(p.report.volume, 24949.43, 0.01);  // 25,141.54 mm^3 while the overlap counted twice
    }
  }
}
