// Suggested skeletons: a bar gives its axis, the con-rod its big-end ring and beam, open meshes a clear refusal.
#include <gtest/gtest.h>

#include <filesystem>

#include "pinch/core/error.h"
#include "pinch/geom/cross_section.h"
#include "pinch/geom/skeleton_suggestion.h"
#include "pinch/grasp/generate.h"
#include "support/test_paths.h"

using namespace pinch;

TEST(SkeletonSuggestion, ABarGivesOneSegmentOnItsAxis) {
  // a 120 x 12 x 12 mm square bar: the medial axis is the x axis, ending one half-width from each end face
  const geom::Part bar = geom::make_part(test::box_mesh({0, 0, 0}, {120, 12, 12}), "bar");
  const geom::SkeletonSuggestion s = geom::suggest_skeleton(bar);
  ASSERT_EQ(s.skeleton.segments.size(), 1u);
  ASSERT_EQ(s.skeleton.nodes.size(), 2u);
  for (const auto& n : s.skeleton.nodes) {
    EXPECT_LT(std::hypot(n.y(), n.z()), 1.0) << n.transpose();
    EXPECT_TRUE(geom::is_inside(bar.mesh, n));
  }
  EXPECT_GT(s.skeleton.length(0), 90.0);
  EXPECT_LT(s.skeleton.length(0), 120.0);
  EXPECT_NEAR(s.median_radius, 6.0, 1.5);  // half the bar's width
  EXPECT_EQ(s.skeleton.part_file, "bar");
}

TEST(SkeletonSuggestion, TheConrodGetsItsRingAndBeamInsideTheSolid) {
  const geom::Part p = geom::load_part(test::source_path("assets/parts/conrod/conrod.stl"), io::Units::kMillimetre);
  const geom::SkeletonSuggestion s = geom::suggest_skeleton(p);
  const auto& k = s.skeleton;
  // a closed loop around the big-end bore makes the graph cyclic: at least as many segments as nodes
  EXPECT_GE(k.segments.size(), k.nodes.size());
  EXPECT_LE(k.segments.size(), 30u);  // "a few" straight segments, not the raw curve (231 vertices)
  EXPECT_GT(s.curve_vertices, 50);
  // the beam runs from the big end (y near 0) to the small end (y = 114): the skeleton spans most of it
  double y0 = 1e9, y1 = -1e9;
  for (const auto& n : k.nodes) y0 = std::min(y0, n.y()), y1 = std::max(y1, n.y());
  EXPECT_GT(y1 - y0, 120.0);
  core::Params params;
  EXPECT_NO_THROW(grasp::check_skeleton(p, k, params, "suggested"));  // every node inside the material
  // Asked again, CGAL's MCF may place curve vertices differently (it orders its polyhedron's handles by address,
  // so the heap's layout matters: 8.6 mm seen under AddressSanitizer), but the suggestion keeps its shape: the ring
  // and every node of one within 5 % of the part's length (4 tolerances, 9.8 mm) of the other's segments
  const geom::SkeletonSuggestion again = geom::suggest_skeleton(p);
  EXPECT_GE(again.skeleton.segments.size(), again.skeleton.nodes.size());
  for (const auto& n : again.skeleton.nodes) EXPECT_LT(core::distance_to_skeleton(k, n), 4 * s.tolerance) << n.transpose();
  for (const auto& n : k.nodes) EXPECT_LT(core::distance_to_skeleton(again.skeleton, n), 4 * s.tolerance) << n.transpose();
}

TEST(SkeletonSuggestion, AnOpenMeshIsRefusedNamingTheFileAndField) {
  core::Mesh m = test::box_mesh({0, 0, 0}, {60, 10, 10});
  m.triangles.pop_back();
  const geom::Part open = geom::make_part(m, "open.stl");
  try {
    geom::suggest_skeleton(open);
    FAIL() << "an open mesh was accepted";
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.file(), "open.stl");
    EXPECT_EQ(e.field(), "mesh");
    EXPECT_NE(std::string(e.what()).find("closed"), std::string::npos);
  }
}

TEST(SkeletonSuggestion, EveryClosedRealPartGetsASkeletonGenerationAccepts) {
  if (!std::filesystem::exists(test::shared_path("parts/real/SOURCES.md"))) GTEST_SKIP() << "../shared/parts/real/ not present";
  for (const char* f : {"regulator_ariac.stl", "bolt_m12_factory.obj", "gear_small_factory.obj", "bracket_wrs.stl",
                        "housing_cap_wrs.stl", "shaft_d_wrs.stl", "plate_featuretype_trimesh.stl"}) {
    SCOPED_TRACE(f);
    const geom::Part p = geom::load_part(test::shared_path(std::string("parts/real/") + f), io::Units::kAuto);
    const geom::SkeletonSuggestion s = geom::suggest_skeleton(p);
    EXPECT_GE(s.skeleton.segments.size(), 1u);
    EXPECT_LE(s.skeleton.segments.size(), 40u);
    core::Params params;
    EXPECT_NO_THROW(grasp::check_skeleton(p, s.skeleton, params, "suggested"));
  }
  // the open ARIAC con-rod: a refusal, not a crash
  const geom::Part open = geom::load_part(test::shared_path("parts/real/conrod_ariac.stl"), io::Units::kAuto);
  EXPECT_THROW(geom::suggest_skeleton(open), core::InputError);
}
