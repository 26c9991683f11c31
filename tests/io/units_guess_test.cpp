// Guessed units: every part of ../shared/parts/real (units from its SOURCES.md), both con-rods, and the project's
// millimetre hex nut and its inch and metre copies come out right.
#include <gtest/gtest.h>

#include <filesystem>

#include "pinch/geom/hex_nut.h"
#include "pinch/geom/messy_variants.h"
#include "pinch/io/mesh_import.h"
#include "pinch/io/stl_writer.h"
#include "support/test_paths.h"

using namespace pinch;

TEST(Units, GuessedFromTheSizeAndTheGrippersOpening) {
  using io::Units;
  // raw extents as in the files
  EXPECT_EQ(io::guess_units({10.0, 11.547, 5.2}, 50), Units::kMillimetre);   // an M6 nut in mm
  EXPECT_EQ(io::guess_units({5.0, 2.5, 1.375}, 50), Units::kInch);           // the trimesh plate, in inches
  EXPECT_EQ(io::guess_units({0.005, 0.005, 0.065}, 50), Units::kMetre);      // a 5 mm shaft in metres
  EXPECT_EQ(io::guess_units({59.4, 161.5, 7.5}, 50), Units::kMillimetre);    // the ARIAC con-rod
  // the gripper is the cue: an 11.5 mm part read as inches is 292 mm across, too wide to close on
  EXPECT_EQ(io::guess_units({11.5, 11.5, 11.5}, 50), Units::kMillimetre);
  EXPECT_EQ(io::guess_units({11.5, 11.5, 11.5}, 300), Units::kMillimetre);   // mm still comes first
  // a part smaller than a bin's usual ones, that no unit makes bin-sized and the gripper can hold: its mm reading
  // (as inches a 5 mm cube is 127 mm, wider than the opening; as metres 5 m)
  EXPECT_EQ(io::guess_units({5.0, 5.0, 5.0}, 50), Units::kMillimetre);
  EXPECT_EQ(io::guess_units({3.0, 3.0, 6.0}, 50), Units::kMillimetre);
  EXPECT_EQ(io::guess_units({1.5, 1.5, 1.5}, 50), Units::kInch);       // 38 mm read as inches is bin-sized and fits
  EXPECT_EQ(io::guess_units({2.5, 2.5, 2.5}, 30), Units::kMillimetre);  // 63.5 mm as inches: too wide for 30
  // nothing fits any unit: the size rule
  EXPECT_EQ(io::guess_units({0.5, 0.5, 0.5}, 1), Units::kMetre);
}

TEST(Units, EveryRealPartAndTheProjectsOwnComeOutRight) {
  struct Case { std::string file; io::Units units; };
  std::vector<Case> cases = {{test::source_path("assets/parts/conrod/conrod.stl"), io::Units::kMillimetre},
                             {test::source_path("assets/parts/conrod/conrod_scan.stl"), io::Units::kMillimetre}};
  if (std::filesystem::exists(test::shared_path("parts/real/SOURCES.md"))) {
    const std::pair<const char*, io::Units> real[] = {
        {"conrod_ariac.stl", io::Units::kMillimetre}, {"regulator_ariac.stl", io::Units::kMetre},
        {"bolt_m12_factory.obj", io::Units::kMetre},  {"gear_small_factory.obj", io::Units::kMetre},
        {"bracket_wrs.stl", io::Units::kMetre},       {"housing_cap_wrs.stl", io::Units::kMetre},
        {"shaft_d_wrs.stl", io::Units::kMetre},       {"plate_featuretype_trimesh.stl", io::Units::kInch}};
    for (const auto& [f, u] : real) cases.push_back({test::shared_path(std::string("parts/real/") + f), u});
  }
  const std::string dir = test::temp_dir();
  io::write_stl(dir + "/nut.stl", geom::make_hex_nut_mesh(), "nut");
  cases.push_back({dir + "/nut.stl", io::Units::kMillimetre});
  for (const auto& v : geom::messy_variants(geom::make_hex_nut_mesh()))
    if (v.name == "inches" || v.name == "metres") {
      io::write_stl(dir + "/" + v.name + ".stl", v.mesh, v.name);
      cases.push_back({dir + "/" + v.name + ".stl", io::parse_units(v.units)});
    }
  for (const auto& c : cases) {
    SCOPED_TRACE(c.file);
    const io::ImportedMesh m = io::import_mesh(c.file, io::Units::kAuto);
    EXPECT_EQ(m.units, c.units);
    EXPECT_TRUE(m.units_guessed || c.file.ends_with(".dae"));
    if (c.file.find("nut") != std::string::npos || c.file.find("inches") != std::string::npos ||
        c.file.find("metres") != std::string::npos)
      EXPECT_NEAR(core::bounds(m.mesh).size().x(), 10.0, 1e-4);  // 10 mm across flats in every copy (float STL)
  }
}
