// Suggested skeletons: a bar gives its axis, the con-rod its big-end ring and beam, open meshes a clear refusal.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include <filesystem>

#include "pinch/core/error.h"
#include "pinch/geom/inside.h"
#include "pinch/geom/skeleton_suggestion.h"
#include "pinch/grasp/generate.h"
#include "support/ring_mesh.h"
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
  // asked again, with the heap laid out differently by everything this process did since: the same skeleton, bit
  // for bit (MCF's edge collapse is run in mesh order, not in its handles' address order)
  std::vector<std::unique_ptr<char[]>> clutter;
  for (int k = 0; k < 1000; ++k) clutter.emplace_back(new char[64 + 37 * k]);
  const geom::SkeletonSuggestion again = geom::suggest_skeleton(p);
  EXPECT_EQ(again.skeleton.nodes, k.nodes);
  EXPECT_EQ(again.skeleton.segments, k.segments);
}

// A scan's count of triangles is clustered and wrapped before the remeshing (a minute's collapse otherwise): the
// fine ring's suggestion is the same loop along the centre line as a coarse ring's, which is remeshed as it is.
TEST(SkeletonSuggestion, AFineScansLoopIsFoundOnACoarseWrapAsACoarseMeshsIs) {
  for (const auto& [nu, nv] : {std::pair{100, 40}, std::pair{420, 250}}) {
    SCOPED_TRACE(nu * nv * 2);
    const geom::Part p = geom::make_part(test::ring_mesh(nu, nv), "ring");
    const geom::SkeletonSuggestion s = geom::suggest_skeleton(p);
    const bool wrapped = std::any_of(s.warnings.begin(), s.warnings.end(),
                                     [](const std::string& w) { return w.find("alpha wrap") != std::string::npos; });
    EXPECT_EQ(wrapped, nu * nv * 2 > 200'000);
    EXPECT_LT(s.remeshed_to, 6000);
    ASSERT_GE(s.skeleton.nodes.size(), 6u);
    EXPECT_EQ(s.skeleton.segments.size(), s.skeleton.nodes.size());  // one loop
    for (const auto& n : s.skeleton.nodes) {
      EXPECT_NEAR(std::hypot(n.x(), n.y()), 30.0, 1.5) << n.transpose();
      EXPECT_NEAR(n.z(), 0.0, 1.5);
    }
  }
}

TEST(SkeletonSuggestion, AnOpenMeshIsRefusedNamingTheFileAndField) {
  core::Mesh m = test::box_mesh({0, 0, 0}, {60, 10, 10});
  m.triangles.pop_back();
  geom::RepairOptions off;  // repaired, the missing face is filled and the box gets its axis (below)
  off.repair = false;
  EXPECT_GE(geom::suggest_skeleton(geom::make_part(m, "open.stl")).skeleton.segments.size(), 1u);
  const geom::Part open = geom::make_part(m, "open.stl", off);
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
  for (const char* f : {"conrod_ariac.stl", "regulator_ariac.stl", "bolt_m12_factory.obj", "gear_small_factory.obj", "bracket_wrs.stl",
                        "housing_cap_wrs.stl", "shaft_d_wrs.stl", "plate_featuretype_trimesh.stl"}) {
    SCOPED_TRACE(f);
    const geom::Part p = geom::load_part(test::shared_path(std::string("parts/real/") + f), io::Units::kAuto);
    const geom::SkeletonSuggestion s = geom::suggest_skeleton(p);
    EXPECT_GE(s.skeleton.segments.size(), 1u);
    EXPECT_LE(s.skeleton.segments.size(), 40u);
    core::Params params;
    EXPECT_NO_THROW(grasp::check_skeleton(p, s.skeleton, params, "suggested"));
  }
  // the open ARIAC con-rod as it comes (--no-repair): a refusal, not a crash
  geom::LoadOptions raw;
  raw.repair.repair = false;
  const geom::Part open = geom::load_part(test::shared_path("parts/real/conrod_ariac.stl"), raw);
  EXPECT_THROW(geom::suggest_skeleton(open), core::InputError);
}
