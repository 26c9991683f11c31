// Bullet piles: the same seed gives the same pile, parts come to rest on the ground, the convex pieces cover the part.
#include <gtest/gtest.h>

#include "pinch/describe/gripper_file.h"
#include "pinch/bin_picking/experiment.h"
#include "pinch/bin_picking/pieces_fit.h"
#include "pinch/bin_picking/pile.h"
#include "pinch/geom/inside.h"
#include "pinch/geom/mesh_queries.h"
#include "pinch/geom/part.h"
#include "pinch/geom/skeleton_suggestion.h"
#include "pinch/geom/messy_variants.h"
#include "pinch/geom/weld.h"
#include "pinch/io/json_files.h"
#include "pinch/io/nominal_file.h"
#include "pinch/io/pile_file.h"
#include "sphere_directions.h"
#include "support/test_paths.h"

using namespace pinch;

namespace {
const geom::Part& conrod() {
  static const geom::Part p = geom::load_part(test::source_path("assets/parts/conrod/conrod.stl"), io::Units::kMillimetre);
  return p;
}
const core::Skeleton& skeleton() {
  static const core::Skeleton s = io::read_skeleton(test::source_path("assets/parts/conrod/skeleton.json"));
  return s;
}

// Each piece's hull as its support values in 300 directions (a polytope that contains the hull).
std::vector<Eigen::Vector3d> directions() { return bin_picking::sphere_directions(300); }
std::vector<std::vector<double>> supports(const std::vector<std::vector<Eigen::Vector3d>>& pieces) {
  const auto dirs = directions();
  std::vector<std::vector<double>> support(pieces.size(), std::vector<double>(dirs.size(), -1e300));
  for (std::size_t p = 0; p < pieces.size(); ++p)
    for (const auto& v : pieces[p])
      for (std::size_t k = 0; k < dirs.size(); ++k) support[p][k] = std::max(support[p][k], dirs[k].dot(v));
  return support;
}

}  // namespace

TEST(Pile, ConvexPiecesCoverTheSolid) {
  const auto pieces = bin_picking::skeleton_convex_pieces(conrod().mesh, skeleton());
  // the skeleton's 7 (shank in 3, three chords, the crown), cut where they bridged, merged back to the cap: the
  // crown apart from the shank, the shank one piece, the ring in four
  ASSERT_EQ(pieces.size(), static_cast<std::size_t>(bin_picking::kMaxConvexPieces));
  // a point of the solid outside all the pieces' support polytopes is uncovered. Without the skeleton in each
  // cloud the big end's wall was.
  const auto dirs = directions();
  const auto support = supports(pieces);
  const core::Bounds box = core::bounds(conrod().mesh);
  int inside = 0, uncovered = 0;
  for (double x = box.min.x() + 0.5; x < box.max.x(); x += 2.0)
    for (double y = box.min.y() + 0.5; y < box.max.y(); y += 2.0)
      for (double z = box.min.z() + 0.5; z < box.max.z(); z += 2.0) {
        const Eigen::Vector3d q(x, y, z);
        if (!geom::is_inside(conrod().mesh, q)) continue;
        ++inside;
        bool covered = false;
        for (std::size_t p = 0; p < pieces.size() && !covered; ++p) {
          covered = true;
          for (std::size_t k = 0; k < dirs.size() && covered; ++k) covered = dirs[k].dot(q) <= support[p][k] + 1e-9;
        }
        uncovered += !covered;
      }
  EXPECT_GT(inside, 5000);
  EXPECT_EQ(uncovered, 0) << "of " << inside << " grid points inside the part";
}

TEST(Pile, ADenseScansPiecesAreThoseOfItsCoarseSurface) {
  // the con-rod cut to 710k triangles gives some 2.5 million surface samples, thinned to one per 0.5 mm cube for
  // the hulls: the pieces must be as many, and each hull's extent in every direction within that cube's diagonal
  const geom::WeldResult dense = geom::weld(geom::subdivided(conrod().mesh, 4));
  ASSERT_GT(dense.mesh.triangles.size(), 700'000u);
  const auto coarse = supports(bin_picking::skeleton_convex_pieces(conrod().mesh, skeleton()));
  const auto fine = supports(bin_picking::skeleton_convex_pieces(dense.mesh, skeleton()));
  ASSERT_EQ(fine.size(), coarse.size());
  double worst = 0.0;
  for (std::size_t p = 0; p < coarse.size(); ++p)
    for (std::size_t k = 0; k < coarse[p].size(); ++k) worst = std::max(worst, std::abs(fine[p][k] - coarse[p][k]));
  EXPECT_LT(worst, 0.5 * std::sqrt(3.0) + 1e-9);
  EXPECT_GT(worst, 1e-6);  // thinned: the dense pieces are not the coarse pieces to the bit
}

TEST(Pile, NoPieceBridgesFromTheBigEndOntoTheShank) {
  // the skeleton's shank segment starts at the big end's crown, so its first piece took the crown's samples and its
  // hull was a wedge from the crown's width to the shank's: MuJoCo's pads closing on a 21 mm section of the shank
  // stopped at 33 mm. Every piece that reaches the shank between the crown (y = 30 mm) and the small end lies
  // within the shank's width.
  for (const auto& piece : bin_picking::skeleton_convex_pieces(conrod().mesh, skeleton())) {
    bool on_shank = false;
    double widest = 0.0;
    for (const auto& p : piece) {
      on_shank |= p.y() > 35.0 && p.y() < 100.0;
      widest = std::max(widest, std::abs(p.x()));
    }
    if (on_shank) EXPECT_LT(widest, 12.0);
  }
}

TEST(Pile, ManyPiecesMergeAlongStraightRunsBeforeCorners) {
  // an L: three 10 mm boxes in a row along x, then a 20 mm arm along y from the row's end. Merging two boxes of
  // the row adds no volume to their hulls; merging across the corner fills a triangle, so it comes last
  auto box = [](Eigen::Vector3d lo, Eigen::Vector3d hi) {
    std::vector<Eigen::Vector3d> c;
    for (int k = 0; k < 8; ++k) c.emplace_back(k & 1 ? hi.x() : lo.x(), k & 2 ? hi.y() : lo.y(), k & 4 ? hi.z() : lo.z());
    return c;
  };
  std::vector<std::vector<Eigen::Vector3d>> clouds = {
      box({0, -1, -1}, {10, 1, 1}), box({10, -1, -1}, {20, 1, 1}), box({20, -1, -1}, {30, 1, 1}), box({29, 0, -1}, {31, 20, 1})};
  const std::vector<std::array<Eigen::Vector3d, 2>> ends = {
      {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(10, 0, 0)}, {Eigen::Vector3d(10, 0, 0), Eigen::Vector3d(20, 0, 0)},
      {Eigen::Vector3d(20, 0, 0), Eigen::Vector3d(30, 0, 0)}, {Eigen::Vector3d(30, 0, 0), Eigen::Vector3d(30, 20, 0)}};
  auto merged = clouds;
  bin_picking::merge_adjacent_pieces(merged, ends, 2);
  ASSERT_EQ(merged.size(), 2u);
  EXPECT_EQ(merged[0].size(), 24u);  // the row, one hull
  EXPECT_EQ(merged[1], clouds[3]);   // the arm, untouched
  auto one = clouds;
  bin_picking::merge_adjacent_pieces(one, ends, 1);
  EXPECT_EQ(one.size(), 1u);
  auto kept = clouds;
  bin_picking::merge_adjacent_pieces(kept, ends, 4);  // at the cap already: nothing changes
  EXPECT_EQ(kept, clouds);
  // pieces that share no end never merge, whatever the cap
  auto apart = clouds;
  const std::vector<std::array<Eigen::Vector3d, 2>> far = {
      {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0)}, {Eigen::Vector3d(2, 0, 0), Eigen::Vector3d(3, 0, 0)},
      {Eigen::Vector3d(4, 0, 0), Eigen::Vector3d(5, 0, 0)}, {Eigen::Vector3d(6, 0, 0), Eigen::Vector3d(7, 0, 0)}};
  bin_picking::merge_adjacent_pieces(apart, far, 1);
  EXPECT_EQ(apart.size(), 4u);
}

TEST(Pile, AMergeThatWouldBridgeAGapWaitsUntilThePiecesAreTooMany) {
  // a U of 4 mm bars, 30 mm across: its arms' hull with the base fills the 22 mm gap between them
  auto box = [](Eigen::Vector3d lo, Eigen::Vector3d hi) {  // its surface, sampled every 1 mm
    std::vector<Eigen::Vector3d> c;
    for (double x = lo.x(); x <= hi.x() + 1e-9; x += 1.0)
      for (double y = lo.y(); y <= hi.y() + 1e-9; y += 1.0)
        for (double z = lo.z(); z <= hi.z() + 1e-9; z += 1.0)
          if (x - lo.x() < 1e-9 || hi.x() - x < 1e-9 || y - lo.y() < 1e-9 || hi.y() - y < 1e-9 || z - lo.z() < 1e-9 ||
              hi.z() - z < 1e-9)
            c.emplace_back(x, y, z);
    return c;
  };
  const std::vector<std::vector<Eigen::Vector3d>> u = {
      box({0, 0, 0}, {15, 4, 4}), box({15, 0, 0}, {30, 4, 4}), box({0, 4, 0}, {4, 30, 4}), box({26, 4, 0}, {30, 30, 4})};
  const Eigen::Vector3d left(2, 2, 2), mid(15, 2, 2), right(28, 2, 2);
  const std::vector<std::array<Eigen::Vector3d, 2>> ends = {
      {left, mid}, {mid, right}, {left, Eigen::Vector3d(2, 28, 2)}, {right, Eigen::Vector3d(28, 28, 2)}};
  auto merged = [&](int most) {
    auto clouds = u;
    bin_picking::merge_adjacent_pieces(clouds, ends, 1, 0.0, 4.0, most);
    return clouds.size();
  };
  EXPECT_EQ(merged(4), 3u);  // the base's halves are one bar, the arms stay apart
  EXPECT_EQ(merged(2), 2u);  // one merge across a corner, the cheapest, because 3 are too many
  EXPECT_EQ(merged(0), 1u);
  auto blind = u;  // without the gap, only the count decides
  bin_picking::merge_adjacent_pieces(blind, ends, 1);
  EXPECT_EQ(blind.size(), 1u);
}

// How far (mm) the deepest point of the pieces' hulls that is outside the solid lies from its surface.
double deepest_phantom(const core::Mesh& solid, const std::vector<std::vector<Eigen::Vector3d>>& pieces) {
  return bin_picking::fit_of_pieces(solid, pieces).deepest_outside;
}

TEST(Pile, ASuggestedSkeletonsPiecesDoNotBridgeTheBigEndToTheShank) {
  // merged down to 8, the suggested skeleton's 14 segments had one hull over the big end's ring and the shank's
  // root, and the pads closed on the air between them. Its pieces now lie as close to the part as the bundled
  // skeleton's do.
  const core::Skeleton suggested = geom::suggest_skeleton(conrod()).skeleton;
  ASSERT_GT(suggested.segments.size(), 8u);
  const auto pieces = bin_picking::skeleton_convex_pieces(conrod().mesh, suggested);
  EXPECT_LE(pieces.size(), static_cast<std::size_t>(bin_picking::kMostConvexPieces));
  const double bundled = deepest_phantom(conrod().mesh, bin_picking::skeleton_convex_pieces(conrod().mesh, skeleton()));
  const double mine = deepest_phantom(conrod().mesh, pieces);
  EXPECT_LT(mine, bundled + 1.0) << pieces.size() << " pieces";
}

TEST(Pile, APiecesFitIsExactForABoxAndAgreesWithTheTestsOwnMeasureOnTheConrod) {
  // a 40 x 10 x 6 mm box along its skeleton: one hull, the box itself, nothing of it outside
  const core::Mesh box = test::box_mesh(Eigen::Vector3d::Zero(), Eigen::Vector3d(40, 10, 6));
  core::Skeleton axis;
  axis.nodes = {Eigen::Vector3d(-15, 0, 0), Eigen::Vector3d(15, 0, 0)};
  axis.segments = {{0, 1}};
  const bin_picking::PiecesFit one = bin_picking::fit_of_pieces(box, bin_picking::skeleton_convex_pieces(box, axis));
  EXPECT_EQ(one.pieces, 1);
  EXPECT_NEAR(one.hull_volume, 40.0 * 10.0 * 6.0, 1e-6);
  EXPECT_LT(one.deepest_outside, 1e-6);
  // the con-rod's pieces cover it (their hulls hold more than the solid) and reach out as far as deepest_phantom says
  const auto pieces = bin_picking::skeleton_convex_pieces(conrod().mesh, skeleton());
  const bin_picking::PiecesFit fit = bin_picking::fit_of_pieces(conrod().mesh, pieces);
  EXPECT_EQ(fit.pieces, bin_picking::kMaxConvexPieces);
  EXPECT_GT(fit.hull_volume, conrod().report.volume);
  // the same depth from a 1 mm grid of the pieces' support polytopes (300 directions, a hair larger than the hulls):
  // the deepest grid point outside the solid lies within a grid cell's diagonal of the estimate
  const auto dirs = directions();
  const auto support = supports(pieces);
  const geom::MeshQueries queries(conrod().mesh);
  const core::Bounds b = core::bounds(conrod().mesh);
  double deepest = 0.0;
  for (double x = b.min.x(); x < b.max.x(); x += 1.0)
    for (double y = b.min.y(); y < b.max.y(); y += 1.0)
      for (double z = b.min.z(); z < b.max.z(); z += 1.0) {
        const Eigen::Vector3d q(x, y, z);
        bool in_a_piece = false;
        for (std::size_t p = 0; p < pieces.size() && !in_a_piece; ++p) {
          in_a_piece = true;
          for (std::size_t k = 0; k < dirs.size() && in_a_piece; ++k) in_a_piece = dirs[k].dot(q) <= support[p][k];
        }
        if (in_a_piece && !queries.inside(q)) deepest = std::max(deepest, queries.distance(q));
      }
  EXPECT_NEAR(fit.deepest_outside, deepest, std::sqrt(3.0));
}

TEST(Pile, ASkeletonOfManySegmentsGetsAtMostTheCapOfPieces) {
  const std::string path = test::shared_path("parts/real/bracket_wrs.stl");
  const geom::Part bracket = geom::load_part(path, io::Units::kMetre);
  const core::Skeleton skel = geom::suggest_skeleton(bracket).skeleton;
  ASSERT_GT(skel.segments.size(), 20u);
  const auto pieces = bin_picking::skeleton_convex_pieces(bracket.solid(), skel);
  EXPECT_GE(pieces.size(), static_cast<std::size_t>(bin_picking::kMaxConvexPieces));
  EXPECT_LE(pieces.size(), static_cast<std::size_t>(bin_picking::kMostConvexPieces));
}

TEST(Pile, RestingPartsBarelyInterpenetrate) {
  // 25 parts: Bullet's separating-axis hull contacts and the redrop rule keep the true meshes within ~1 mm
  // (GJK contacts let them rest up to 6 mm inside each other)
  core::PileSpec spec;
  spec.seed = 1;
  core::Pile p = bin_picking::simulate_pile(conrod().mesh, skeleton(), conrod().report.centre_of_mass, spec);
  bin_picking::measure_penetration(conrod().mesh, p);
  EXPECT_GT(p.touching_pairs, 5) << "a pile, not parts lying apart";
  EXPECT_LT(p.max_penetration, 1.5);
}

TEST(Pile, PenetrationTakenWhilePartsComeToRestIsWhatMeasuringAfterwardsGives) {
  // the drops' own depths against measure_penetration's pass over the finished pile: the same pairs, the same depth
  const bin_picking::PileModel model(conrod().mesh, skeleton(), conrod().report.centre_of_mass);
  for (unsigned seed : {1u, 2u, 3u}) {
    core::PileSpec spec;
    spec.seed = seed;
    const core::Pile measured = bin_picking::simulate_pile(model, spec, true);
    core::Pile after = bin_picking::simulate_pile(model, spec);
    EXPECT_EQ(after.touching_pairs, 0);
    bin_picking::measure_penetration(model, after);
    EXPECT_GT(after.touching_pairs, 5) << "a pile, not parts lying apart";
    EXPECT_EQ(measured.touching_pairs, after.touching_pairs) << seed;
    EXPECT_EQ(measured.max_penetration, after.max_penetration) << seed;
    ASSERT_EQ(measured.poses.size(), after.poses.size());
    for (std::size_t i = 0; i < after.poses.size(); ++i) EXPECT_TRUE(measured.poses[i].matrix() == after.poses[i].matrix());
  }
}

TEST(Pile, SameSeedSamePileAndPartsRestOnTheGround) {
  core::PileSpec spec;
  spec.count = 6;
  spec.seed = 3;
  const core::Pile a = bin_picking::simulate_pile(conrod().mesh, skeleton(), conrod().report.centre_of_mass, spec);
  const core::Pile b = bin_picking::simulate_pile(conrod().mesh, skeleton(), conrod().report.centre_of_mass, spec);
  ASSERT_EQ(a.poses.size(), 6u);
  for (std::size_t i = 0; i < a.poses.size(); ++i) EXPECT_TRUE(a.poses[i].matrix() == b.poses[i].matrix()) << i;
  spec.seed = 4;
  const core::Pile c = bin_picking::simulate_pile(conrod().mesh, skeleton(), conrod().report.centre_of_mass, spec);
  EXPECT_FALSE(a.poses[0].matrix() == c.poses[0].matrix());
  // at rest: nothing below the ground beyond the collision margin, and the first part lies flat-ish on it
  for (const auto& T : a.poses) {
    double lowest = 1e300;
    for (const auto& v : conrod().mesh.vertices) lowest = std::min(lowest, (T * v).z());
    EXPECT_GT(lowest, -1.0);
    EXPECT_LT(lowest, 100.0);
  }
  double lowest0 = 1e300;
  for (const auto& v : conrod().mesh.vertices) lowest0 = std::min(lowest0, (a.poses[0] * v).z());
  EXPECT_NEAR(lowest0, 0.0, 1.0) << "the first part dropped lies on the ground";
}

TEST(Pile, FileRoundTripAndPenetrationReport) {
  core::PileSpec spec;
  spec.count = 5;
  core::Pile p = bin_picking::simulate_pile(conrod().mesh, skeleton(), conrod().report.centre_of_mass, spec);
  bin_picking::measure_penetration(conrod().mesh, p);
  EXPECT_LT(p.max_penetration, 1.5) << "convex pieces cover the part; deeper means the physics went wrong";
  const std::string path = test::temp_dir() + "/pile.json";
  io::write_pile(path, p);
  const core::Pile q = io::read_pile(path);
  ASSERT_EQ(q.poses.size(), p.poses.size());
  for (std::size_t i = 0; i < p.poses.size(); ++i) EXPECT_NEAR((q.poses[i].matrix() - p.poses[i].matrix()).norm(), 0.0, 1e-9);
  EXPECT_DOUBLE_EQ(q.max_penetration, p.max_penetration);
  EXPECT_EQ(q.redrops, p.redrops);
}

TEST(Experiment, SameResultsWithOneOrTwoThreads) {
  const auto nominal = io::read_nominal_grasps(test::source_path("assets/parts/conrod/nominal.json"));
  std::vector<Eigen::Isometry3d> n;
  for (const auto& g : nominal) n.push_back(g.pose());
  bin_picking::ExperimentSpec spec;
  spec.piles = 3;
  spec.pile.count = 6;
  spec.evaluate.candidates = 4;
  spec.measure_penetration = false;
  spec.threads = 1;
  const auto gripper = describe::read_gripper_file(test::source_path("assets/grippers/parallel_jaw_50.json"));
  const auto a = bin_picking::run_experiment(conrod(), skeleton(), gripper, n, n, spec);
  spec.threads = 2;
  const auto b = bin_picking::run_experiment(conrod(), skeleton(), gripper, n, n, spec);
  ASSERT_EQ(a.piles.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(a.piles[i].valid_generated, b.piles[i].valid_generated);
    EXPECT_EQ(a.piles[i].valid_nominal, b.piles[i].valid_nominal);
    EXPECT_EQ(a.piles[i].valid_generated, a.piles[i].valid_nominal) << "the same set on both sides";
  }
  EXPECT_EQ(a.test.p_two_sided, 1.0);
}
