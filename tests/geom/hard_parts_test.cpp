// The hard mesh classes (hard_parts.h): each is the class it names, and each gets a suggested skeleton down the
// fallback chain (MCF on the repaired mesh, MCF on an alpha wrap, a principal axis), the same in two runs.
#include <gtest/gtest.h>

#include <map>

#include "pinch/core/error.h"
#include "pinch/geom/conrod.h"
#include "pinch/geom/hard_parts.h"
#include "pinch/geom/hex_nut.h"
#include "pinch/geom/inside.h"
#include "pinch/geom/mesh_repair.h"
#include "pinch/geom/mesh_report.h"
#include "pinch/geom/part.h"
#include "pinch/geom/skeleton_suggestion.h"
#include "pinch/geom/weld.h"
#include "pinch/grasp/generate.h"
#include "pinch/io/mesh_import.h"
#include "support/test_paths.h"

using namespace pinch;

namespace {
std::map<std::string, geom::HardPart> hard() {
  std::map<std::string, geom::HardPart> out;
  for (auto& h : geom::hard_parts(geom::weld(geom::make_conrod_mesh({})).mesh, geom::make_hex_nut_mesh())) {
    const double to_mm = h.units == "m" ? 1000.0 : h.units == "in" ? 25.4 : 1.0;
    for (auto& v : h.mesh.vertices) v *= to_mm;
    out.emplace(h.name, std::move(h));
  }
  return out;
}
// each hard part as make-test-parts writes it (STL or COLLADA), read back as a user's file is
std::vector<std::pair<std::string, std::string>> written_hard_parts() {
  const std::string dir = test::temp_dir();
  std::vector<std::pair<std::string, std::string>> files;
  for (const auto& h : geom::hard_parts(geom::weld(geom::make_conrod_mesh({})).mesh, geom::make_hex_nut_mesh()))
    files.emplace_back(h.name, geom::write_hard_part(h, dir));
  return files;
}
}  // namespace

TEST(HardParts, EachIsTheMeshClassItNames) {
  const auto parts = hard();
  ASSERT_EQ(parts.size(), 7u);
  // the pinched con-rod: one edge with four faces, and zero-area slivers the weld keeps (no two corners equal)
  const geom::WeldResult pinched = geom::weld(parts.at("conrod_pinched_edge").mesh);
  EXPECT_EQ(geom::analyse_mesh(pinched.mesh).non_manifold_edges, 1);
  int zero_area = 0;
  for (int t = 0; t < static_cast<int>(pinched.mesh.triangles.size()); ++t) zero_area += core::face_area(pinched.mesh, t) < 1e-9;
  EXPECT_EQ(zero_area, 2);
  // the double-sided coupling: every face twice (the nut's and a tetrahedron's), and the weld keeps one of each
  // pair: a mesh closed by its edges whose one pinched vertex no manifold surface takes
  const auto& coupling = parts.at("coupling_double_sided").mesh;
  EXPECT_EQ(coupling.triangles.size(), 2 * (geom::make_hex_nut_mesh().triangles.size() + 4));
  const geom::WeldResult single = geom::weld(coupling);
  EXPECT_EQ(single.duplicate_triangles, static_cast<int>(coupling.triangles.size() / 2));
  EXPECT_EQ(geom::analyse_mesh(single.mesh).boundary_edges, 0);
  EXPECT_EQ(geom::analyse_mesh(single.mesh).non_manifold_edges, 0);
  EXPECT_NE(geom::remeshing_defect(single.mesh).find("do not fit a manifold surface"), std::string::npos);
  // the hammer: nine shells before any repair, in inches, about 13.5 in tall
  const geom::MeshReport hammer = geom::analyse_mesh(geom::weld(parts.at("hammer_inch").mesh).mesh);
  EXPECT_GT(hammer.boundary_edges, 0);
  EXPECT_GT(hammer.non_manifold_edges, 0);
  EXPECT_NEAR(core::bounds(parts.at("hammer_inch").mesh).size().z(), 13.5 * 25.4, 1e-6);
  // the dome: open along its one rim of 96 edges, 470 mm across
  const auto& dome = parts.at("dome_sheet_metres").mesh;
  EXPECT_EQ(io::count_boundary_edges(dome), 96u);
  EXPECT_NEAR(core::bounds(dome).size().x(), 470.0, 1e-6);
  EXPECT_NEAR(core::bounds(dome).size().z(), 140.0, 1e-6);
  // the gear: closed, 32 mm across its tips
  const geom::MeshReport gear = geom::analyse_mesh(parts.at("gear_many_teeth").mesh);
  EXPECT_TRUE(gear.closed);
  EXPECT_NEAR(core::bounds(parts.at("gear_many_teeth").mesh).size().x(), 32.0, 0.05);
  EXPECT_GT(gear.volume, 0.0);
  // the specks: the con-rod's faces, then 18 per patch, one per lone triangle and the pillow's two
  const core::Mesh conrod = geom::weld(geom::make_conrod_mesh({})).mesh;
  const auto& specks = parts.at("conrod_scan_specks").mesh;
  EXPECT_EQ(specks.triangles.size(), conrod.triangles.size() + 18 * geom::kSpeckPatches + geom::kSpeckTriangles + 2);
  EXPECT_EQ(geom::analyse_mesh(geom::weld(specks).mesh).shells, 1 + geom::kSpeckPatches + geom::kSpeckTriangles + 1);
}

// A scan's specks are dropped, each counted, and what is left is the con-rod: its volume and its bounding box
TEST(HardParts, AScansFloatingSpecksAreDroppedAndThePartIsWhole) {
  const geom::Part clean = geom::make_part(geom::weld(geom::make_conrod_mesh({})).mesh, "conrod");
  for (const auto& [name, file] : written_hard_parts()) {
    if (name != "conrod_scan_specks") continue;
    const geom::Part part = geom::load_part(file, io::Units::kAuto);
    EXPECT_EQ(part.repair.stray_pieces, geom::kSpeckPatches + geom::kSpeckTriangles + 1);
    // the fills close each speck first: a patch's 12-edge rim takes 10 faces, a lone triangle one, and the pillow,
    // one of its faces dropped as a duplicate, is a lone triangle again
    const int specks = geom::kSpeckPatches + geom::kSpeckTriangles + 1;
    EXPECT_EQ(part.repair.duplicate_faces, 1);
    EXPECT_EQ(part.repair.holes_filled, specks);
    EXPECT_EQ(part.repair.fill_faces, 10 * geom::kSpeckPatches + geom::kSpeckTriangles + 1);
    EXPECT_EQ(part.repair.stray_faces, 18 * geom::kSpeckPatches + geom::kSpeckTriangles + 1 + part.repair.fill_faces);
    EXPECT_TRUE(part.report.closed);
    EXPECT_FALSE(part.repair.wrapped);
    EXPECT_NEAR(part.report.volume, clean.report.volume, 1e-6 * clean.report.volume);
    EXPECT_LT((part.report.bounds.min - clean.report.bounds.min).norm(), 1e-4);
    EXPECT_LT((part.report.bounds.max - clean.report.bounds.max).norm(), 1e-4);
  }
}

TEST(HardParts, EverySuggestionTakesTheFallbackChainAndRepeats) {
#if defined(PINCH_ADDRESS_SANITIZED) || defined(PINCH_THREAD_SANITIZED)
  // the sanitizer stage runs these parts' suggestions through the command line in the any-part loop
  GTEST_SKIP() << "run in the any-part loop under sanitizers";
#endif
  // what each one's suggestion must come from; "wrap" is MCF on an alpha wrap
  const std::map<std::string, std::string> method = {
      {"conrod_pinched_edge", "mean-curvature flow on an alpha wrap"}, {"cup_rolled_rim_metres", "mean-curvature flow on an alpha wrap"},
      {"coupling_double_sided", "mean-curvature flow"},  // its pinched corner split, it crosses nowhere
      {"hammer_inch", "mean-curvature flow on an alpha wrap"},
      {"gear_many_teeth", "principal axis"}, {"conrod_scan_specks", "mean-curvature flow"}};
  for (const auto& [name, file] : written_hard_parts()) {
    SCOPED_TRACE(name);
    const geom::Part part = geom::load_part(file, io::Units::kAuto);
    ASSERT_TRUE(part.has_solid());
    if (name == "dome_sheet_metres") {
      // read in metres (470 mm, not inches), and refused with its size and the one place a gripper reaches it
      EXPECT_EQ(part.units, io::Units::kMetre);
      try {
        geom::suggest_skeleton(part);
        ADD_FAILURE() << "a 470 mm sheet got a skeleton inside its wrap";
      } catch (const core::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("470 x 470 x 140 mm"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("anywhere but its rim"), std::string::npos) << e.what();
      }
      continue;
    }
    const geom::SkeletonSuggestion s = geom::suggest_skeleton(part);
    EXPECT_EQ(s.method, method.at(name));
    ASSERT_FALSE(s.skeleton.segments.empty());
    // generation accepts it: every node inside the solid
    EXPECT_NO_THROW(grasp::check_skeleton(part, s.skeleton, core::Params{}, name));
    const geom::SkeletonSuggestion again = geom::suggest_skeleton(part);
    EXPECT_EQ(again.skeleton.nodes, s.skeleton.nodes);
    EXPECT_EQ(again.skeleton.segments, s.skeleton.segments);
    EXPECT_EQ(again.warnings, s.warnings);
  }
}

TEST(RemeshingDefect, NamesTheFirstDefectOfEachKind) {
  const core::Mesh box = test::box_mesh({0, 0, 0}, {40, 20, 10});
  EXPECT_EQ(geom::remeshing_defect(box), "");
  core::Mesh open = box;
  open.triangles.pop_back();
  EXPECT_EQ(geom::remeshing_defect(open), "the surface is not closed");
  // a zero-area sliver closing an edge split at its midpoint (as the pinched con-rod has)
  core::Mesh sliver = box;
  const Eigen::Vector3i t = sliver.triangles[0];
  sliver.vertices.push_back(0.5 * (sliver.vertices[t[0]] + sliver.vertices[t[1]]));
  const int s = static_cast<int>(sliver.vertices.size()) - 1;
  sliver.triangles[0] = Eigen::Vector3i(t[0], s, t[2]);
  sliver.triangles.emplace_back(s, t[1], t[2]);
  sliver.triangles.emplace_back(t[1], s, t[0]);
  EXPECT_EQ(geom::remeshing_defect(sliver), "1 faces have zero area");
  // a stray triangle stored back to back beside the box: closed, but a flat pillow isotropic remeshing crashes on
  core::Mesh pillow = box;
  const int p0 = static_cast<int>(pillow.vertices.size());
  pillow.vertices.insert(pillow.vertices.end(), {{100, 0, 0}, {101, 0, 0}, {100, 1, 0}});
  pillow.triangles.emplace_back(p0, p0 + 1, p0 + 2), pillow.triangles.emplace_back(p0, p0 + 2, p0 + 1);
  EXPECT_EQ(geom::remeshing_defect(pillow), "1 pieces enclose almost no volume");
  // repaired, the pillow is gone and the box is what is left
  const geom::Part repaired = geom::make_part(pillow, "pillow");
  EXPECT_EQ(repaired.repair.stray_pieces, 1);
  EXPECT_NEAR(repaired.report.volume, 40.0 * 20 * 10, 1e-9);
  // two boxes through each other: closed and manifold, but crossing
  core::Mesh two = box;
  const core::Mesh other = test::box_mesh({20, 0, 0}, {20, 8, 8});  // x 10..30 through the first's x = 20 face
  const int base = static_cast<int>(two.vertices.size());
  two.vertices.insert(two.vertices.end(), other.vertices.begin(), other.vertices.end());
  for (const auto& f : other.triangles) two.triangles.push_back(f + Eigen::Vector3i::Constant(base));
  const std::string crossing = geom::remeshing_defect(two);
  EXPECT_NE(crossing.find("pairs of faces cross"), std::string::npos) << crossing;
  const int pairs = std::stoi(crossing);
  EXPECT_GT(pairs, 0);
  EXPECT_EQ(geom::remeshing_defect(two, pairs), "");  // as many crossings as the fills made: benign
  // the winding inside test counts the overlap of the two boxes inside, where parity would not
  EXPECT_TRUE(geom::is_inside(two, {15, 0.3, 0.2}));   // in both
  EXPECT_TRUE(geom::is_inside(two, {-10, 0.3, 0.2}));  // in the first only
  EXPECT_TRUE(geom::is_inside(two, {25, 0.3, 0.2}));   // in the second only
  EXPECT_FALSE(geom::is_inside(two, {0, 0.3, 7}));
  EXPECT_FALSE(geom::is_inside(two, {25, 0.3, 4.5}));
}

TEST(AlphaWrap, IsClosedAndWoundOutwards) {
  const core::Mesh wrap = geom::alpha_wrap(test::box_mesh({0, 0, 0}, {40, 20, 10}), 2.0, 0.1);
  const geom::MeshReport r = geom::analyse_mesh(wrap);
  EXPECT_TRUE(r.closed);
  EXPECT_FALSE(r.inside_out);
  // the box's volume, plus at most the offset all round
  EXPECT_GT(r.volume, 40.0 * 20 * 10);
  EXPECT_LT(r.volume, 40.2 * 20.2 * 10.2);
}

TEST(MeshRepairPinched, TwoBoxesMeetingAtACornerAreSplitThereAndNotCalledCrossing) {
  // closed and consistently wound, every edge on two faces, but one vertex shared by two boxes: no CGAL surface
  // takes it as it is, so the repair runs and splits it; the boxes touching at that corner cross nowhere
  core::Mesh m = test::box_mesh({0, 0, 0}, {20, 20, 20});
  const core::Mesh other = test::box_mesh({20, 20, 20}, {20, 20, 20});
  const int base = static_cast<int>(m.vertices.size());
  m.vertices.insert(m.vertices.end(), other.vertices.begin(), other.vertices.end());
  for (const auto& f : other.triangles) m.triangles.push_back(f + Eigen::Vector3i::Constant(base));
  const geom::WeldResult w = geom::weld(m);
  ASSERT_EQ(w.merged_vertices, 1);
  EXPECT_TRUE(geom::analyse_mesh(w.mesh).closed);
  EXPECT_NE(geom::remeshing_defect(w.mesh).find("do not fit a manifold surface"), std::string::npos);
  const geom::Part p = geom::make_part(m, "corner.stl");
  EXPECT_EQ(p.repair.split_vertices, 1);
  EXPECT_EQ(p.repair.self_intersections, 0);
  EXPECT_EQ(geom::remeshing_defect(p.solid()), "");
  EXPECT_NEAR(p.report.volume, 2 * 8000.0, 1e-6);
  // the same at 1e150 mm (a fuzzer's input): the corner is told from a crossing by exact predicates, without a
  // constructed intersection point, which overflowed there and stopped the process in GMP
  core::Mesh far = m;
  for (auto& v : far.vertices) v *= 1e150;
  const geom::Part q = geom::make_part(far, "far.stl");
  EXPECT_EQ(q.repair.split_vertices, 1);
  EXPECT_EQ(q.repair.self_intersections, 0);
}
