// Skeleton, gripper and parameter files: round trips, and one clear error per kind of bad field.
#include <gtest/gtest.h>

#include "pinch/describe/gripper_file.h"
#include "pinch/core/error.h"
#include "pinch/io/json_files.h"
#include "pinch/io/nominal_file.h"
#include "pinch/io/grasp_selection_file.h"
#include "support/test_paths.h"

using namespace pinch;

namespace {
std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}
const char* kSkeleton = R"({"format":"pinch-skeleton","version":1,"nodes":[[0,0,0],[0,10,0],[5,10,0]],"segments":[[0,1],[1,2]]})";
}  // namespace

TEST(JsonFiles, RoundTrips) {
  core::Skeleton s = io::parse_skeleton(kSkeleton, "s.json");
  s.part_file = "p.stl";
  EXPECT_EQ(io::parse_skeleton(io::skeleton_to_json(s), "x").nodes, s.nodes);
  core::GripperSpec g;
  g.max_opening = 42.5;
  EXPECT_DOUBLE_EQ(describe::parse_gripper_file(io::gripper_to_json(g), "g", ".").max_opening, 42.5);
  core::Params p;
  p.epsilon = 1.5;
  p.rho = {3, 5, 3};
  const core::Params q = io::parse_params(io::params_to_json(p), "p");
  EXPECT_DOUBLE_EQ(q.epsilon, 1.5);
  EXPECT_EQ(q.rho[1], 5);
  EXPECT_TRUE(std::isnan(q.average_radius));
}

TEST(JsonFiles, BadFieldsAreNamed) {
  auto skel = [](const std::string& t) { return error_of([&] { io::parse_skeleton(t, "s.json"); }); };
  EXPECT_EQ(skel(R"({"format":"pinch-skeleton","version":1,"nodes":[[0,0,0],[0,0,0]],"segments":[[0,1]]})"),
            "s.json: segments[0]: zero-length segment");
  EXPECT_EQ(skel(R"({"format":"pinch-skeleton","version":1,"nodes":[[0,0,0],[0,1,0]],"segments":[[0,1],[1,0]]})"),
            "s.json: segments[1]: duplicate of segments[0]");
  EXPECT_EQ(skel(R"({"format":"pinch-skeleton","version":1,"nodes":[[0,0,0],[0,1,0]],"segments":[[0,2]]})"),
            "s.json: segments[0]: node index out of range 0..1");
  EXPECT_EQ(skel(R"({"format":"pinch-skeleton","version":1,"nodes":[[0,0,0],[0,1,0]],"segments":[[0,1]],"colour":1})"),
            "s.json: colour: unknown field");
  EXPECT_EQ(skel(R"({"format":"pinch-skeleton","version":1,"nodes":[[0,"a",0],[0,1,0]],"segments":[[0,1]]})"),
            "s.json: nodes[0]: expected numbers");
  EXPECT_EQ(skel(R"({"format":"pinch-skeleton","version":1,"nodes":[[0,1e999,0],[0,1,0]],"segments":[[0,1]]})"),
            "s.json: a number is out of range (too large for a double)");
  EXPECT_EQ(skel(R"({"format":"pinch-skeleton","version":1,"nodes":[[NaN,0,0]]})"), "s.json: not valid JSON at byte 50");
  EXPECT_EQ(skel(R"({"format":"pinch-skel)"), "s.json: not valid JSON at byte 22");
  EXPECT_EQ(skel("[1,2]"), "s.json: expected a JSON object");

  const std::string g = io::gripper_to_json(core::GripperSpec{});
  auto grip = [](const std::string& t) { return error_of([&] { describe::parse_gripper_file(t, "g.json", "."); }); };
  std::string narrow = g;
  narrow.replace(narrow.find("\"palm_width\": 90.0"), 18, "\"palm_width\": 20.0");
  EXPECT_NE(grip(narrow).find("g.json: palm_width: narrower"), std::string::npos);
  std::string negative = g;
  negative.replace(negative.find("\"max_opening\": 50.0"), 19, "\"max_opening\": -5.0");
  EXPECT_NE(grip(negative).find("g.json: max_opening: value"), std::string::npos);
  EXPECT_EQ(error_of([] { io::parse_params(R"({"format":"pinch-params","version":1,"rho":[3,4,3]})", "p.json"); }),
            "p.json: rho: each size must be an odd integer from 1 to 99");
  EXPECT_EQ(error_of([] { io::read_skeleton("/nonexistent/s.json"); }), "/nonexistent/s.json: no such file");
}

TEST(JsonFiles, BundledAssetsParse) {
  EXPECT_EQ(io::read_skeleton(test::source_path("assets/parts/conrod/skeleton.json")).segments.size(), 5u);
  EXPECT_DOUBLE_EQ(describe::read_gripper_file(test::source_path("assets/grippers/parallel_jaw_50.json")).max_opening, 50.0);
  const auto nominal = io::read_nominal_grasps(test::source_path("assets/parts/conrod/nominal.json"));
  ASSERT_EQ(nominal.size(), 6u);
  for (const auto& n : nominal) {
    const Eigen::Matrix3d R = n.pose().linear();
    EXPECT_NEAR((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-12);
    EXPECT_NEAR(R.determinant(), 1.0, 1e-12);
  }
}

TEST(JsonFiles, AGraspSetClosedUnderSymmetriesRoundTrips) {
  core::GraspSelection set;
  Eigen::Isometry3d g = Eigen::Translation3d(1, 39.5, -2) * Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized());
  set.grasps.push_back({{0, 5, 10, 1}, g, 0.027, 201.9, 0.21, 5.7, {{"p_hold", 0.9}}});
  const Eigen::Isometry3d turn(Eigen::Translation3d(0, 32.7, 0) * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitY()) *
                               Eigen::Translation3d(0, -32.7, 0));
  core::close_under_symmetries(set, {Eigen::Isometry3d::Identity(), turn});
  const std::string path = test::temp_dir() + "/set.json";
  io::write_grasp_selection(path, set);
  const core::GraspSelection back = io::read_grasp_selection(path);
  ASSERT_EQ(back.grasps.size(), 2u);
  ASSERT_EQ(back.symmetries.size(), 1u);
  EXPECT_TRUE(back.symmetries[0].isApprox(turn, 1e-15));
  EXPECT_EQ(back.grasps[0].symmetry, 0);
  EXPECT_EQ(back.grasps[1].symmetry, 1);
  EXPECT_TRUE(back.grasps[1].pose.isApprox(turn * g, 1e-15));
  EXPECT_EQ(back.grasps[1].measures, set.grasps[0].measures);
}
