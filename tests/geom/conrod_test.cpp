// The bundled con-rod: rebuilt by the generator exactly as committed, closed, con-rod sized, skeleton inside.
#include <gtest/gtest.h>

#include <set>

#include "pinch/geom/conrod.h"
#include "pinch/geom/inside.h"
#include "pinch/geom/part.h"
#include "pinch/core/atomic_file.h"
#include "pinch/io/json_files.h"
#include "pinch/io/mesh_import.h"
#include "pinch/io/sha256.h"
#include "support/test_paths.h"

using namespace pinch;

TEST(Conrod, BundledFilesAreWhatTheGeneratorMakes) {
  const std::string dir = test::temp_dir();
  std::string out;
  ASSERT_EQ(test::run(test::pinch_binary() + " make-conrod -o " + dir, &out), 0) << out;
  EXPECT_EQ(io::sha256_file(dir + "/nominal.json"), io::sha256_file(test::source_path("assets/parts/conrod/nominal.json")));
  // the scan-like part byte for byte from this compiler (gcc made the bundled file); another compiler's libm may
  // round a noise term differently in the last bit, so there the same triangles with corners within 1e-6 mm
  if (io::sha256_file(dir + "/conrod_scan.stl") != io::sha256_file(test::source_path("assets/parts/conrod/conrod_scan.stl"))) {
#if defined(__clang__)
    const core::Mesh made = io::import_mesh(dir + "/conrod_scan.stl", io::Units::kMillimetre).mesh;
    const core::Mesh kept = io::import_mesh(test::source_path("assets/parts/conrod/conrod_scan.stl"), io::Units::kMillimetre).mesh;
    ASSERT_EQ(made.triangles.size(), kept.triangles.size());
    ASSERT_EQ(made.vertices.size(), kept.vertices.size());
    double worst = 0.0;
    for (std::size_t i = 0; i < made.vertices.size(); ++i) worst = std::max(worst, (made.vertices[i] - kept.vertices[i]).norm());
    EXPECT_LT(worst, 1e-6) << "mm";
#else
    ADD_FAILURE() << "conrod_scan.stl is not what the generator makes";
#endif
  }
  // the CAD part: CGAL's corefinement may triangulate one near-degenerate spot (where the shank's flat side meets a
  // vertex of the small end's circle) differently from run to run (3 of 2,772 triangles seen), so the rebuilt file
  // is compared as a solid: the same vertices, triangle count, volume and area
  const geom::Part a = geom::load_part(dir + "/conrod.stl", io::Units::kMillimetre);
  const geom::Part b = geom::load_part(test::source_path("assets/parts/conrod/conrod.stl"), io::Units::kMillimetre);
  EXPECT_EQ(a.mesh.triangles.size(), b.mesh.triangles.size());
  EXPECT_NEAR(a.report.volume, b.report.volume, 1e-6 * b.report.volume);
  double area_a = 0, area_b = 0;
  for (int t = 0; t < static_cast<int>(a.mesh.triangles.size()); ++t) area_a += core::face_area(a.mesh, t);
  for (int t = 0; t < static_cast<int>(b.mesh.triangles.size()); ++t) area_b += core::face_area(b.mesh, t);
  EXPECT_NEAR(area_a, area_b, 1e-6 * area_b);
  auto key = [](const Eigen::Vector3d& v) { return std::array<float, 3>{float(v.x()), float(v.y()), float(v.z())}; };
  std::set<std::array<float, 3>> va, vb;
  for (const auto& v : a.mesh.vertices) va.insert(key(v));
  for (const auto& v : b.mesh.vertices) vb.insert(key(v));
  EXPECT_TRUE(va == vb) << va.size() << " against " << vb.size() << " vertices";
  // the skeleton is the same but for the part hash it records
  core::Skeleton sa = io::read_skeleton(dir + "/skeleton.json"), sb = io::read_skeleton(test::source_path("assets/parts/conrod/skeleton.json"));
  EXPECT_EQ(sa.nodes, sb.nodes);
  EXPECT_EQ(sa.segments, sb.segments);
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
