// Rating on estimates: Kendall's τ-b, the height map's columns as obstacles, the clearance, and the sensed verbs
// as a user runs them (the same bytes twice, a pile nobody can see).
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "pinch/bin_picking/pile.h"
#include "pinch/collide/scene_collider.h"
#include "pinch/core/atomic_file.h"
#include "pinch/describe/gripper_file.h"
#include "pinch/geom/part.h"
#include "pinch/grasp/generate.h"
#include "pinch/grasp/score.h"
#include "pinch/grasp/select.h"
#include "pinch/io/json_files.h"
#include "pinch/sensing/sensed_rating.h"
#include "support/test_paths.h"

namespace pinch::sensing {
namespace {

TEST(SensedRating, KendallsTauBCountsConcordantPairsAndTies) {
  EXPECT_DOUBLE_EQ(kendall_tau_b({1, 2, 3, 4}, {10, 20, 30, 40}), 1.0);
  EXPECT_DOUBLE_EQ(kendall_tau_b({1, 2, 3, 4}, {4, 3, 2, 1}), -1.0);
  EXPECT_NEAR(kendall_tau_b({1, 2, 3, 4}, {1, 3, 2, 4}), 4.0 / 6.0, 1e-12);  // 5 concordant, 1 discordant
  // one tie in a: (3 − 2) / √((5)(6)) with pairs (1,2) tied in a only
  EXPECT_NEAR(kendall_tau_b({1, 1, 2, 3}, {1, 2, 3, 4}), 5.0 / std::sqrt(5.0 * 6.0), 1e-12);
  EXPECT_TRUE(std::isnan(kendall_tau_b({1}, {2})));
}

TEST(SensedRating, AColumnUnderTheFingersBlocksThemUnlessItIsTheCandidatesOwn) {
  core::Mesh none;
  core::GripperSpec g;
  collide::SceneCollider scene(none, {}, g);
  // one 2 mm column 50 mm tall at x = 30 (under finger 2 of a gripper centred at the origin: its inner face at x = 25)
  scene.set_height_map(collide::HeightMap::of_points({{30.0, 0.0, 50.0}}, {7}, 2.0));
  const auto at = [](double z) { return Eigen::Isometry3d(Eigen::Translation3d(0, 0, z) * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX())); };
  // gripper z points down: its fingertips are insertion_depth (10 mm) below the grasp point
  EXPECT_TRUE(scene.blocker(at(70.0), -1).free());
  EXPECT_EQ(scene.blocker(at(55.0), -1).kind, collide::Blocker::Kind::kSensed);
  EXPECT_TRUE(scene.blocker(at(55.0), 7).free()) << "the candidate's own column";
  // grown by 1 mm the gripper meets a column 0.5 mm outside its finger's outer face
  collide::SceneCollider near(none, {}, with_clearance(g, 1.0));
  near.set_height_map(collide::HeightMap::of_points({{33.5, 0.0, 50.0}}, {-1}, 1.0));
  EXPECT_EQ(near.blocker(at(55.0), -1).kind, collide::Blocker::Kind::kSensed);
  collide::SceneCollider exact(none, {}, g);
  exact.set_height_map(collide::HeightMap::of_points({{33.5, 0.0, 50.0}}, {-1}, 1.0));
  EXPECT_TRUE(exact.blocker(at(55.0), -1).free());
}

// The con-rod's half turn about its long axis maps it onto itself, but its grasp set is not symmetric: a pile whose
// true poses are all turned by it is the same pile, and the sensed rating's comparison must not change.
TEST(SensedRating, ThePilesTrueRatingIsTakenInTheSymmetricFrameTheEstimateFound) {
  const geom::Part part = geom::load_part(test::source_path("assets/parts/conrod/conrod.stl"), io::Units::kMillimetre);
  const core::Skeleton skeleton = io::read_skeleton(test::source_path("assets/parts/conrod/skeleton.json"));
  const core::GripperSpec gripper = describe::read_gripper_file(test::source_path("assets/grippers/parallel_jaw_50.json"));
  const core::Params params;  // Table I
  core::GraspSet set = grasp::generate_grasps(part, skeleton, gripper, params);
  grasp::score_grasps(set, params);
  std::vector<Eigen::Isometry3d> grasps;
  for (std::size_t i : grasp::top_by_quality(set, 10.0)) grasps.push_back(set.samples[i].pose);
  const core::Pile pile = bin_picking::simulate_pile(part.mesh, skeleton, part.report.centre_of_mass, core::PileSpec{});
  Sensor sensor(read_camera(test::source_path("assets/cameras/d435_overhead.json")), part.mesh);
  ASSERT_EQ(sensor.symmetries().size(), 2u);
  const Eigen::Isometry3d& flip = sensor.symmetries()[0].isApprox(Eigen::Isometry3d::Identity()) ? sensor.symmetries()[1] : sensor.symmetries()[0];
  const SensedPile s = sensor.sense(pile, {});
  core::Pile turned = pile;
  SensedPile s_turned = s;
  const core::Bounds b = core::bounds(part.mesh);
  for (std::size_t t = 0; t < pile.poses.size(); ++t) {
    turned.poses[t] = pile.poses[t] * flip;
    if (const int e = s.truth[t].estimate; e >= 0)
      s_turned.truth[t].error = pose_error(s.estimated.poses[e], turned.poses[t], sensor.symmetries(), 0.5 * (b.min + b.max));
  }
  const SensedRating a = rate_sensed(part.mesh, s, pile, gripper, grasps, {}), c = rate_sensed(part.mesh, s_turned, turned, gripper, grasps, {});
  ASSERT_GE(a.compared, 5);
  int named = 0;
  for (std::size_t t = 0; t < pile.poses.size(); ++t)
    if (s.truth[t].estimate >= 0) {
      ++named;
      EXPECT_EQ(a.truth.all[t].free_grasps, c.truth.all[t].free_grasps) << "part " << t;
    }
  EXPECT_GE(named, a.compared);
  EXPECT_DOUBLE_EQ(a.kendall_tau, c.kendall_tau);
  // no noise and estimates a few tenths of a millimetre off: the sensed counts rank the candidates as the true ones do
  EXPECT_GE(a.kendall_tau, 0.8);
}

TEST(SensedCli, SensesEvaluatesAndPicksFromTheCameraTheSameBytesTwiceAndSaysWhenNothingIsVisible) {
  const std::string dir = test::temp_dir(), pinch = test::pinch_binary();
  const std::string part = test::source_path("assets/parts/conrod/conrod.stl"), skel = test::source_path("assets/parts/conrod/skeleton.json");
  const std::string cam = test::source_path("assets/cameras/d435_overhead.json");
  std::string out;
  ASSERT_EQ(test::run(pinch + " generate " + part + " --units mm -s " + skel + " -g " + test::source_path("assets/grippers/parallel_jaw_50.json") +
                          " -o " + dir + "/g.h5", &out), 0) << out;  // Table I
  ASSERT_EQ(test::run(pinch + " select " + dir + "/g.h5 --top 10% -o " + dir + "/top.json", &out), 0) << out;
  ASSERT_EQ(test::run(pinch + " pile " + part + " --units mm -s " + skel + " --count 10 --seed 1 -o " + dir + "/pile.json", &out), 0) << out;
  const std::string sense = pinch + " sense " + dir + "/pile.json --units mm --camera " + cam + " --noise nguyen --sensor-seed 3";
  ASSERT_EQ(test::run(sense + " -o " + dir + "/a.json --depth-png " + dir + "/d.png --cloud-ply " + dir + "/c.ply", &out), 0) << out;
  ASSERT_EQ(test::run(sense + " -o " + dir + "/b.json", &out), 0) << out;
  EXPECT_EQ(core::read_file(dir + "/a.json"), core::read_file(dir + "/b.json"));
  const auto j = nlohmann::json::parse(core::read_file(dir + "/a.json"));
  EXPECT_EQ(j["format"], "pinch-sensed-pile");
  EXPECT_EQ(j["quaternion_order"], "w x y z");
  EXPECT_NE(j["estimation"]["method"].get<std::string>().find("point-pair feature votes"), std::string::npos) << "the default method";
  EXPECT_GE(j["truth"]["recall"].get<double>(), 0.6);
  EXPECT_EQ(core::read_file(dir + "/c.ply").rfind("ply\nformat binary_little_endian 1.0\n", 0), 0u);
  ASSERT_EQ(test::run(pinch + " evaluate " + dir + "/pile.json --units mm --grasps " + dir + "/top.json --sensed " + cam + " --json", &out), 0) << out;
  const auto e = nlohmann::json::parse(out);
  EXPECT_GE(e["generated"]["valid_options"].get<int>(), 1);
  ASSERT_EQ(test::run(pinch + " pick " + dir + "/pile.json --units mm -s " + skel + " --grasps " + dir + "/top.json --sensed " + cam +
                          " -o " + dir + "/picks.json", &out), 0) << out;
  const auto p = nlohmann::json::parse(core::read_file(dir + "/picks.json"));
  ASSERT_EQ(p["picks"].size(), 1u);
  EXPECT_EQ(p["sensed"]["noise"], "none");
  ASSERT_EQ(test::run(pinch + " clear " + dir + "/pile.json --units mm -s " + skel + " --grasps " + dir + "/top.json --sensed " + cam +
                          " --max-attempts 2 -o " + dir + "/clear.json", &out), 0) << out;
  const auto c = nlohmann::json::parse(core::read_file(dir + "/clear.json"));
  EXPECT_EQ(c["sensed"]["camera"], cam);
  EXPECT_GE(c["sets"]["G"]["attempts"].size(), 1u);
  // a camera looking up sees nothing: a clear message, no crash, exit 0
  core::write_file_atomically(dir + "/up.json", R"({"format": "pinch-camera", "version": 1, "pose": {"position_mm": [0, 0, 700], "quaternion_wxyz": [1, 0, 0, 0]}})");
  ASSERT_EQ(test::run(pinch + " sense " + dir + "/pile.json --units mm --camera " + dir + "/up.json", &out), 0) << out;
  EXPECT_NE(out.find("no part visible"), std::string::npos) << out;
}

}  // namespace
}  // namespace pinch::sensing
