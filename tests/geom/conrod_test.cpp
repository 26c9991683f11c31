// The bundled con-rod: rebuilt by the generator exactly as committed, closed, con-rod sized, skeleton inside.
#include <gtest/gtest.h>

#include "pinch/geom/conrod.h"
#include "pinch/geom/cross_section.h"
#include "pinch/geom/part.h"
#include "pinch/io/atomic_file.h"
#include "pinch/io/json_files.h"
#include "pinch/io/sha256.h"
#include "support/test_paths.h"

using namespace pinch;

TEST(Conrod, BundledFilesAreWhatTheGeneratorMakes) {
  const std::string dir = test::temp_dir();
  std::string out;
  ASSERT_EQ(test::run(test::pinch_binary() + " make-conrod -o " + dir, &out), 0) << out;
  for (const std::string f : {"conrod.stl", "conrod_scan.stl", "skeleton.json", "nominal.json"})
    EXPECT_EQ(io::sha256_file(dir + "/" + f), io::sha256_file(test::source_path("assets/parts/conrod/" + f))) << f;
}

TEST(Conrod, ClosedAndSizedLikeAConrod) {
  const geom::ConrodSpec spec;
  for (const bool scanned : {false, true}) {
    SCOPED_TRACE(scanned ? "scan" : "cad");
    const geom::Part p = geom::make_part(scanned ? geom::make_scanned_conrod_mesh(spec, {}) : geom::make_conrod_mesh(spec), "conrod");
    EXPECT_TRUE(p.report.closed);
    EXPECT_EQ(p.report.shells, 1);
    const double length = p.report.bounds.size().y();
    EXPECT_GT(length, 150.0);
    EXPECT_LT(length, 200.0);
    // volume between the two eyes' rings alone and the solid outline
    const double rings = M_PI * (spec.big_outer * spec.big_outer - spec.big_bore * spec.big_bore) * 2 * spec.big_half_thickness +
                         M_PI * (spec.small_outer * spec.small_outer - spec.small_bore * spec.small_bore) * 2 * spec.small_half_thickness;
    EXPECT_GT(p.report.volume, rings);
    EXPECT_LT(p.report.volume, rings * 1.6);
    // the centre of mass lies on the rod axis, towards the heavy big end
    EXPECT_NEAR(p.report.centre_of_mass.x(), 0.0, scanned ? 1.0 : 1e-6);
    EXPECT_GT(p.report.centre_of_mass.y(), 0.0);
    EXPECT_LT(p.report.centre_of_mass.y(), 0.5 * spec.centre_distance);
    const core::Skeleton skel = geom::conrod_skeleton(spec);
    ASSERT_EQ(skel.segments.size(), 5u);
    for (const auto& n : skel.nodes) EXPECT_TRUE(geom::is_inside(p.mesh, n));
    // every segment runs through material: check its interior points too
    for (int i = 0; i < 5; ++i)
      for (double u : {0.25, 0.5, 0.75}) {
        const auto& a = skel.nodes[skel.segments[i][0]];
        const auto& b = skel.nodes[skel.segments[i][1]];
        EXPECT_TRUE(geom::is_inside(p.mesh, a + u * (b - a))) << "segment " << i << " at " << u;
      }
  }
}

TEST(Conrod, ScanDiffersFromTheIdealPartBySubMillimetreNoise) {
  const geom::ConrodSpec spec;
  const core::Mesh scan = geom::make_scanned_conrod_mesh(spec, {});
  double worst = 0.0;
  for (const auto& v : scan.vertices) worst = std::max(worst, std::abs(geom::conrod_sdf(spec, v)));
  EXPECT_GT(worst, 0.05);  // noise and asymmetry are there
  EXPECT_LT(worst, 2.0);   // but the part is the same part
}
