// The true-mesh interpenetration by BVH queries against a brute-force reference (every vertex in the other part's
// box, ray-parity inside test, distance to every triangle), and on an analytic case.
#include <gtest/gtest.h>

#include <filesystem>

#include "penetration_gauge.h"
#include "pinch/bin_picking/pile.h"
#include "pinch/geom/inside.h"
#include "pinch/geom/part.h"
#include "pinch/geom/skeleton_suggestion.h"
#include "pinch/io/json_files.h"
#include "support/test_paths.h"

using namespace pinch;

namespace {
double point_triangle_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                               const Eigen::Vector3d& c) {
  // by sampling the triangle's plane projection and its edges: exact enough for a reference at 1e-9
  const Eigen::Vector3d n = (b - a).cross(c - a).normalized();
  const Eigen::Vector3d q = p - n * n.dot(p - a);
  auto inside_edge = [&](const Eigen::Vector3d& u, const Eigen::Vector3d& v) { return n.dot((v - u).cross(q - u)) >= 0; };
  if (inside_edge(a, b) && inside_edge(b, c) && inside_edge(c, a)) return (p - q).norm();
  auto seg = [&](const Eigen::Vector3d& u, const Eigen::Vector3d& v) {
    const double t = std::clamp((p - u).dot(v - u) / (v - u).squaredNorm(), 0.0, 1.0);
    return (u + t * (v - u) - p).norm();
  };
  return std::min({seg(a, b), seg(b, c), seg(c, a)});
}

// the deepest vertex of either part inside the other, tested one vertex at a time
double brute_force_depth(const core::Mesh& m, const Eigen::Isometry3d& A, const Eigen::Isometry3d& B) {
  double deepest = 0;
  const core::Bounds box = core::bounds(m);
  for (const auto& [from, into] : {std::pair{A, B}, std::pair{B, A}}) {
    const Eigen::Isometry3d into_T_from = into.inverse() * from;
    for (const auto& v : m.vertices) {
      const Eigen::Vector3d p = into_T_from * v;
      if ((p.array() < box.min.array()).any() || (p.array() > box.max.array()).any()) continue;
      if (!geom::is_inside(m, p)) continue;
      double d = 1e300;
      for (const auto& t : m.triangles)
        d = std::min(d, point_triangle_distance(p, m.vertices[t[0]], m.vertices[t[1]], m.vertices[t[2]]));
      deepest = std::max(deepest, d);
    }
  }
  return deepest;
}
}  // namespace

TEST(Penetration, TwoBoxesPushedTogetherByAKnownDepth) {
  const core::Mesh box = test::box_mesh({0, 0, 0}, {20, 20, 20});
  // the second box moved by (17, 3, 2): its corner (7, -7, -8) is inside the first, 2 mm below its bottom face
  // being the nearest (x and y faces are 3 mm away); the first's corner (10, 10, 10) is as deep inside the second
  const Eigen::Isometry3d A = Eigen::Isometry3d::Identity();
  const Eigen::Isometry3d B(Eigen::Translation3d(17, 3, 2));
  const std::vector<Eigen::Isometry3d> poses{A, B};
  const collide::SceneCollider scene(box, poses, core::GripperSpec{});
  const bin_picking::PenetrationGauge gauge(box);
  const double d = gauge.depth(scene, poses, 0, 1);
  EXPECT_NEAR(d, 2.0, 1e-9);
  EXPECT_NEAR(d, brute_force_depth(box, A, B), 1e-9);
  // apart: nothing
  const std::vector<Eigen::Isometry3d> apart{A, Eigen::Isometry3d(Eigen::Translation3d(30, 0, 0))};
  const collide::SceneCollider far(box, apart, core::GripperSpec{});
  EXPECT_EQ(gauge.depth(far, apart, 0, 1), 0.0);
}

TEST(Penetration, EqualsTheBruteForceDepthOnPiles) {
  std::vector<std::pair<geom::Part, core::Skeleton>> parts;
  parts.emplace_back(geom::load_part(test::source_path("assets/parts/conrod/conrod.stl"), io::Units::kMillimetre),
                     io::read_skeleton(test::source_path("assets/parts/conrod/skeleton.json")));
  if (std::filesystem::exists(test::shared_path("parts/real/SOURCES.md"))) {
    geom::Part housing = geom::load_part(test::shared_path("parts/real/housing_cap_wrs.stl"), io::Units::kAuto);
    core::Skeleton s = geom::suggest_skeleton(housing).skeleton;
    parts.emplace_back(std::move(housing), std::move(s));
  }
  for (const auto& [part, skel] : parts) {
    SCOPED_TRACE(part.file);
    core::PileSpec spec;
    spec.count = 12;
    spec.seed = 3;
    core::Pile pile = bin_picking::simulate_pile(part.solid(), skel, part.report.centre_of_mass, spec);
    bin_picking::measure_penetration(part.solid(), pile);
    const collide::SceneCollider scene(part.solid(), pile.poses, core::GripperSpec{});
    double worst = 0;
    int pairs = 0;
    for (int i = 0; i < static_cast<int>(pile.poses.size()); ++i)
      for (int j : scene.parts_touching(i))
        if (j > i) worst = std::max(worst, brute_force_depth(part.solid(), pile.poses[i], pile.poses[j])), ++pairs;
    EXPECT_EQ(pairs, pile.touching_pairs);
    EXPECT_GT(pairs, 0);
    EXPECT_NEAR(pile.max_penetration, worst, 1e-6);
    // the con-rod's piles are within the redrop limit; the housing cap (a cup whose hull pieces fill its bore, so
    // parts nest deeper than their hulls allow) can keep a last drop past it after kMaxDrops tries
    EXPECT_LT(pile.max_penetration, part.file.find("housing") == std::string::npos ? 1.5 : 2.0);
  }
}
