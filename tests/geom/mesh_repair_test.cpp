// Repair on import on the project's own messy variants (make-test-parts): each kind of damage counted and undone,
// a clean part left exactly as it was, and an open shell given a closed alpha-wrapped stand-in.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "pinch/geom/conrod.h"
#include "pinch/geom/hex_nut.h"
#include "pinch/geom/inside.h"
#include "pinch/geom/mesh_repair.h"
#include "pinch/geom/messy_variants.h"
#include "pinch/geom/part.h"
#include "pinch/geom/weld.h"
#include "support/ring_mesh.h"
#include "support/test_paths.h"

using namespace pinch;

namespace {
const geom::MessyVariant& variant(const std::vector<geom::MessyVariant>& all, const std::string& name) {
  for (const auto& v : all)
    if (v.name == name) return v;
  throw std::runtime_error("no variant " + name);
}
const std::vector<geom::MessyVariant>& nut_variants() {
  static const auto v = geom::messy_variants(geom::make_hex_nut_mesh(), 1);
  return v;
}
const std::vector<geom::MessyVariant>& conrod_variants() {
  static const auto v = geom::messy_variants(geom::weld(geom::make_conrod_mesh({})).mesh, 1);
  return v;
}
double volume_of(const core::Mesh& m) { return geom::make_part(m, "clean").report.volume; }
}  // namespace

TEST(MeshRepair, TheHexNutIsClosedAndHasItsAnalyticVolume) {
  const geom::HexNutSpec s;
  const geom::Part p = geom::make_part(geom::make_hex_nut_mesh(s), "nut");
  EXPECT_TRUE(p.report.closed);
  EXPECT_FALSE(p.repair.changed());
  // hexagon area minus the 24-gon bore, times the thickness
  const double hexagon = std::sqrt(3.0) / 2 * s.across_flats * s.across_flats;
  const double bore = 0.5 * s.bore_segments * std::pow(s.bore / 2, 2) * std::sin(2 * M_PI / s.bore_segments);
  EXPECT_NEAR(p.report.volume, (hexagon - bore) * s.thickness, 1e-9 * p.report.volume);
  EXPECT_NEAR(p.report.bounds.size().x(), s.across_flats, 1e-9);
  EXPECT_NEAR(p.report.bounds.size().y(), 2 * s.across_flats / std::sqrt(3.0), 1e-9);
}

TEST(MeshRepair, DoubledFacesAreDroppedAndTheVolumeIsWhole) {
  for (const auto* set : {&nut_variants(), &conrod_variants()}) {
    const auto& v = variant(*set, "doubled_faces");
    const geom::Part p = geom::make_part(v.mesh, v.name);
    EXPECT_TRUE(p.report.closed);
    EXPECT_EQ(p.repair.duplicate_faces, static_cast<int>(v.mesh.triangles.size() / 2));
    EXPECT_NEAR(p.report.volume, volume_of(variant(*set, "unshared_vertices").mesh), 1e-6 * p.report.volume);
  }
}

// a face cut finer than its neighbour leaves a vertex on the neighbour's edge: every such edge was a border, the
// con-rod came apart into 180 shells and its wrap (16 mm off the surface) weighed four times the part
TEST(MeshRepair, TJunctionsAreClosedAndTheVolumeIsWhole) {
  for (const auto* set : {&nut_variants(), &conrod_variants()}) {
    const auto& v = variant(*set, "t_junctions");
    const geom::Part p = geom::make_part(v.mesh, v.name);
    EXPECT_TRUE(p.report.closed);
    EXPECT_FALSE(p.repair.wrapped);
    EXPECT_EQ(p.repair.holes_filled, 0);
    EXPECT_GT(p.repair.t_junctions, 0);
    EXPECT_EQ(p.report.shells, 1);
    EXPECT_NEAR(p.report.volume, volume_of(variant(*set, "unshared_vertices").mesh), 1e-6 * p.report.volume);
  }
  // a part with true holes and no T-junction keeps its repair as it was: no snapping
  const geom::Part holes = geom::make_part(variant(conrod_variants(), "punched_holes").mesh, "holes");
  EXPECT_EQ(holes.repair.t_junctions, 0);
}

TEST(MeshRepair, ShuffledWindingIsReorientedOutwards) {
  const double clean = volume_of(geom::make_hex_nut_mesh());
  for (const auto* set : {&nut_variants(), &conrod_variants()}) {
    const auto& v = variant(*set, "shuffled_winding");
    const geom::Part p = geom::make_part(v.mesh, v.name);
    EXPECT_TRUE(p.report.closed);
    EXPECT_EQ(p.report.inconsistent_edges, 0);
    EXPECT_GT(p.repair.reoriented_faces, 0);
    EXPECT_GT(p.report.volume, 0.0);
    if (set == &nut_variants()) EXPECT_NEAR(p.report.volume, clean, 1e-9 * clean);
    // without repair the winding stays inconsistent and the part is open to every later step
    geom::RepairOptions off;
    off.repair = false;
    const geom::Part raw = geom::make_part(v.mesh, v.name, off);
    EXPECT_FALSE(raw.report.closed);
    EXPECT_GT(raw.report.inconsistent_edges, 0);
    EXPECT_FALSE(raw.repair.enabled);
    EXPECT_FALSE(raw.has_solid());
  }
}

TEST(MeshRepair, PunchedHolesAreFilled) {
  const auto& v = variant(conrod_variants(), "punched_holes");
  const geom::Part p = geom::make_part(v.mesh, v.name);
  EXPECT_TRUE(p.report.closed);
  EXPECT_GE(p.repair.holes_filled, 1);
  EXPECT_GT(p.repair.fill_faces, 0);
  EXPECT_FALSE(p.repair.wrapped);
  const double clean = volume_of(geom::weld(geom::make_conrod_mesh({})).mesh);
  EXPECT_NEAR(p.report.volume, clean, 0.01 * clean);  // the fills are flat where faces were
}

TEST(MeshRepair, AClosedPartIsKeptExactlyAsItWas) {
  const core::Mesh m = geom::weld(geom::make_conrod_mesh({})).mesh;
  const geom::Part p = geom::make_part(m, "clean");
  geom::RepairOptions off;
  off.repair = false;
  const geom::Part q = geom::make_part(m, "clean", off);
  ASSERT_EQ(p.mesh.vertices.size(), q.mesh.vertices.size());
  ASSERT_EQ(p.mesh.triangles.size(), q.mesh.triangles.size());
  for (std::size_t i = 0; i < p.mesh.triangles.size(); ++i) ASSERT_EQ(p.mesh.triangles[i], q.mesh.triangles[i]);
  for (std::size_t i = 0; i < p.mesh.vertices.size(); ++i) ASSERT_EQ(p.mesh.vertices[i], q.mesh.vertices[i]);
  EXPECT_FALSE(p.repair.changed());
  EXPECT_EQ(p.repair.self_intersections, 0);  // corefinement makes a clean solid
}

TEST(MeshRepair, TheBundledScanLikeConrodDoesNotCrossItself) {
  // the scan-like generator's I-beam pockets once had sharp inner edges, where the mesher folded faces into each
  // other (66 crossing pairs); the bundled file and a fresh one from the generator are both clean
  const geom::Part bundled = geom::load_part(test::source_path("assets/parts/conrod/conrod_scan.stl"), io::Units::kMillimetre);
  EXPECT_EQ(bundled.repair.self_intersections, 0);
  EXPECT_FALSE(bundled.repair.changed());
  geom::ScanEffects other;
  other.seed = 11;
  other.noise_amplitude = 0.5;  // strong enough that the projection alone makes faces cross
  const geom::Part fresh = geom::make_part(geom::weld(geom::make_scanned_conrod_mesh({}, other)).mesh, "scan, seed 11");
  EXPECT_EQ(fresh.repair.self_intersections, 0);
}

TEST(MeshRepair, SelfIntersectionsAreCountedNotChanged) {
  // a closed box whose corner is pushed through its opposite face: each face of the fold crossing another is a
  // self-intersecting pair (two shells that cross are united instead: shell_union_test.cpp)
  core::Mesh m = test::box_mesh({0, 0, 0}, {10, 10, 10});
  m.vertices[7] = {-8, 1, 2};
  const geom::Part p = geom::make_part(m, "boxes");
  EXPECT_GT(p.repair.self_intersections, 0);
  EXPECT_EQ(p.mesh.triangles.size(), 12u);
  EXPECT_TRUE(p.report.closed);
  // the online verbs skip the count: the same part, the count -1 and no line about it
  geom::RepairOptions online;
  online.count_self_intersections = false;
  const geom::Part q = geom::make_part(m, "boxes", online);
  EXPECT_EQ(q.repair.self_intersections, -1);
  EXPECT_EQ(q.mesh.vertices, p.mesh.vertices);
  EXPECT_EQ(q.mesh.triangles, p.mesh.triangles);
  EXPECT_EQ(q.report.volume, p.report.volume);
  auto mentions = [](const geom::Part& part) {
    return std::count_if(part.warnings.begin(), part.warnings.end(),
                         [](const std::string& w) { return w.find("self-intersecting") != std::string::npos; });
  };
  EXPECT_EQ(mentions(p), 1);
  EXPECT_EQ(mentions(q), 0);
}

TEST(MeshRepair, AnOpenShellGetsAClosedWrapNearItsSurface) {
  // a dome: the upper half of a sphere of radius 20 mm, open at its rim, as a depth camera sees a part
  core::Mesh dome;
  const int rings = 12, sectors = 32;
  const double r = 20;
  dome.vertices.emplace_back(0, 0, r);
  for (int i = 1; i <= rings; ++i)
    for (int j = 0; j < sectors; ++j) {
      const double a = M_PI / 2 * i / rings, b = 2 * M_PI * j / sectors;
      dome.vertices.emplace_back(r * std::sin(a) * std::cos(b), r * std::sin(a) * std::sin(b), r * std::cos(a));
    }
  auto at = [&](int i, int j) { return i == 0 ? 0 : 1 + (i - 1) * sectors + (j % sectors); };
  for (int j = 0; j < sectors; ++j) dome.triangles.emplace_back(0, at(1, j), at(1, j + 1));
  for (int i = 1; i < rings; ++i)
    for (int j = 0; j < sectors; ++j) {
      dome.triangles.emplace_back(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      dome.triangles.emplace_back(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
  geom::RepairOptions o;
  o.max_hole_fraction = 0.1;  // the rim is the whole opening: too large to fill, so the wrap must close it
  const geom::Part p = geom::make_part(dome, "dome", o);
  EXPECT_FALSE(p.report.closed);
  ASSERT_TRUE(p.repair.wrapped);
  EXPECT_EQ(p.repair.holes_left, 1);
  EXPECT_NEAR(p.repair.largest_hole_left, 2 * r * std::sqrt(2.0), 0.1);  // the rim's box diagonal
  // alpha reaches past the rim, but not past the part's own size
  EXPECT_DOUBLE_EQ(p.repair.wrap_alpha, std::min(p.report.bounds.diagonal(), geom::kWrapHoleFactor * p.repair.largest_hole_left));
  EXPECT_TRUE(p.has_solid());
  const geom::MeshReport w = geom::analyse_mesh(p.wrap);
  EXPECT_TRUE(w.closed);
  // the wrap closes the dome: at least the half ball's volume, and the centre of mass inside its box
  EXPECT_GT(p.report.volume, 2.0 / 3.0 * M_PI * r * r * r * 0.9);
  EXPECT_EQ(p.report.mass_method, "solid (alpha wrap)");
  EXPECT_TRUE((p.report.centre_of_mass.array() >= p.report.bounds.min.array() - 1.0).all());
  EXPECT_TRUE((p.report.centre_of_mass.array() <= p.report.bounds.max.array() + 1.0).all());
  EXPECT_GT(p.repair.wrap_distance, 0.0);
  EXPECT_LT(p.repair.wrap_distance, p.repair.wrap_alpha + 2 * p.repair.wrap_offset);
  // contacts stay on the real surface: the part's mesh is the dome itself
  EXPECT_EQ(p.mesh.triangles.size(), dome.triangles.size());
}

TEST(MeshRepair, TheReportReadsAsJsonAndLines) {
  const auto& v = variant(nut_variants(), "doubled_faces");
  const geom::Part p = geom::make_part(v.mesh, v.name);
  const std::string j = p.repair.to_json();
  EXPECT_NE(j.find("\"duplicate_faces\": 120"), std::string::npos) << j;
  EXPECT_NE(j.find("\"wrapped\": false"), std::string::npos) << j;
  bool said = false;
  for (const auto& l : p.repair.lines()) said |= l == "120 duplicate faces dropped (either winding)";
  EXPECT_TRUE(said);
}

// A lost face around a bore (the nut's top) or a scan's missing underside around the ring's hole: the cycles in one
// plane are closed together, flat, and the bore stays open; filled one by one, the bore was capped and the outside
// wrapped at its own size, a solid blob.
TEST(MeshRepair, AFlatOpeningAroundABoreIsClosedFlatAndTheBoreStaysOpen) {
  const core::Mesh nut = geom::make_hex_nut_mesh();
  const geom::Part clean = geom::make_part(nut, "nut");
  for (const auto& v : geom::messy_variants(nut)) {
    if (v.name != "cut_open") continue;
    const geom::Part p = geom::make_part(v.mesh, "nut_cut_open");
    EXPECT_EQ(p.repair.openings_capped, 1);
    EXPECT_EQ(p.repair.capped_cycles, 2);
    EXPECT_FALSE(p.repair.wrapped);
    EXPECT_TRUE(p.report.closed);
    EXPECT_NEAR(p.report.volume, clean.report.volume, 1e-6 * clean.report.volume);  // cut at the top face's own plane
    EXPECT_FALSE(geom::is_inside(p.mesh, clean.report.centre_of_mass));              // the bore is open
  }
  // the ring cut below z = -5 by its triangles' centroids: a ragged rim with ears, trimmed before the cap
  core::Mesh cut = test::ring_mesh(200, 80);
  std::erase_if(cut.triangles, [&](const Eigen::Vector3i& t) {
    return cut.vertices[t[0]].z() + cut.vertices[t[1]].z() + cut.vertices[t[2]].z() < -15.0;
  });
  const geom::Part r = geom::make_part(cut, "ring_cut");
  EXPECT_EQ(r.repair.openings_capped, 1);
  EXPECT_FALSE(r.repair.wrapped);
  EXPECT_TRUE(r.report.closed);
  // the torus less the tube's segment below the cap, (pi r^2 - segment(d)) 2 pi R: the ragged rim lies within one
  // tube step (0.5 mm at z = -5) above the cut, and the cap on the rim's plane
  auto below = [](double d) { return (M_PI * 64 - (64 * std::acos(d / 8) - d * std::sqrt(64 - d * d))) * 2 * M_PI * 30; };
  EXPECT_GT(r.report.volume, below(4.4));
  EXPECT_LT(r.report.volume, below(5.0));
  EXPECT_FALSE(geom::is_inside(r.mesh, Eigen::Vector3d(0, 0, 0)));  // the ring's hole
  EXPECT_TRUE(geom::is_inside(r.mesh, Eigen::Vector3d(30, 0, -4)));   // the tube just above the cut
}
