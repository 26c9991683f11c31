// Gripper models from descriptions: the three real hands' openings, TCP and pad travel against SOURCES.md, a grasp
// across a block touching where the pads are, and the box gripper written as URDF giving the box gripper's grasps.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "pinch/core/error.h"
#include "pinch/describe/box_gripper_urdf.h"
#include "pinch/describe/gripper_file.h"
#include "pinch/geom/part.h"
#include "pinch/grasp/generate.h"
#include "pinch/grasp/score.h"
#include "pinch/grasp/single_grasp.h"
#include "pinch/io/json_files.h"
#include "support/test_paths.h"

using namespace pinch;

namespace {
core::GripperSpec hand(const std::string& name, describe::GripperModelFacts* facts = nullptr) {
  return describe::read_gripper_file(test::source_path("assets/grippers/" + name + ".json"), facts);
}

// the contacts of a grasp at G = identity across a block centred on G, `width` along the pinching direction
std::vector<core::Contact> block_contacts(const core::GripperSpec& g, double width, double z_lo, double z_hi) {
  const geom::Part part = geom::make_part(test::box_mesh({0.0, 0.0, 0.5 * (z_lo + z_hi)}, {width, 10.0, z_hi - z_lo}), "block");
  core::Params params;
  const grasp::SingleGrasp s = grasp::evaluate_grasp(part, g, params, Eigen::Isometry3d::Identity());
  EXPECT_EQ(s.status, core::GraspStatus::kContacts) << g.name;
  return s.contacts;
}
}  // namespace

TEST(GripperModel, FrankaHandOpensTo80mmWithItsPadsAtTheTcp) {
  describe::GripperModelFacts f;
  const core::GripperSpec g = hand("franka_hand", &f);
  ASSERT_TRUE(g.meshes);
  EXPECT_NEAR(g.max_opening, 80.0, 0.5) << "SOURCES.md: jaw gap 2q, 0-80 mm";
  EXPECT_EQ(f.min_opening, 0.0) << "the pads meet (the decimated finger overlaps its twin by 0.3 mm at q = 0)";
  EXPECT_NEAR(f.pad_height[0], 53.7 - 36.2, 0.5) << "pad faces span finger z 36.2-53.7 mm";
  // G at the pads' centre: hand z 94.6-112.1 mm, centred at about 103.4 mm, the TCP
  EXPECT_NEAR(f.root_T_gripper.translation().z(), 103.4, 0.5);
  ASSERT_TRUE(f.gripper_T_tcp);
  EXPECT_LT(f.gripper_T_tcp->translation().norm(), 0.5);
  EXPECT_TRUE(g.meshes->pad_path.empty()) << "prismatic fingers: the pads move along x only";
  // the approach is hand +z, the pinching direction hand y
  EXPECT_NEAR(f.root_T_gripper.linear().col(2).z(), 1.0, 1e-6);
  EXPECT_NEAR(std::abs(f.root_T_gripper.linear().col(0).y()), 1.0, 1e-6);
  EXPECT_EQ(g.meshes->solids[2].triangles.size(), 200u) << "hand.stl";
  EXPECT_EQ(g.meshes->solids[0].triangles.size(), 32u) << "finger.stl";
}

TEST(GripperModel, SchunkWsgOpens5To115mmBetweenItsTips) {
  describe::GripperModelFacts f;
  const core::GripperSpec g = hand("schunk_wsg_50", &f);
  EXPECT_NEAR(g.max_opening, 115.0, 0.05);
  EXPECT_NEAR(f.min_opening, 5.0, 0.05);
  EXPECT_NEAR(g.pad_length, 20.0, 0.05) << "tip face y 21-41 mm";
  // pad centre at model y 59 mm; the root link (body) sits at model y -49.133 mm
  EXPECT_NEAR(f.root_T_gripper.translation().y(), 59.0 + 49.133, 0.1);
  EXPECT_NEAR(f.root_T_gripper.linear().col(2).y(), 1.0, 1e-9) << "approach = model +y";
}

TEST(GripperModel, RobotiqPadsFollowTheirPathAlongTheApproach) {
  describe::GripperModelFacts f;
  const core::GripperSpec g = hand("robotiq_2f_85", &f);
  EXPECT_NEAR(g.max_opening, 86.0, 0.1);
  EXPECT_NEAR(f.min_opening, 1.5, 0.1);
  EXPECT_NEAR(f.root_T_gripper.translation().z(), 130.3, 0.1);
  EXPECT_NEAR(g.pad_length, 37.5, 0.01) << "the pad box's 37.5 mm";
  const core::GraspRegion r = core::grasp_region(g);
  ASSERT_TRUE(r.pad_path);
  // SOURCES.md: pad centre z 130.3, 136.9, 141.6, 144.0, 144.3 mm at gaps 86.0, 67.4, 46.6, 24.3, 1.5 mm
  EXPECT_NEAR(core::pad_shift(r, 86.0), 0.0, 0.05);
  EXPECT_NEAR(core::pad_shift(r, 67.4), 136.9 - 130.3, 0.2);
  EXPECT_NEAR(core::pad_shift(r, 46.6), 141.6 - 130.3, 0.2);
  EXPECT_NEAR(core::pad_shift(r, 24.3), 144.0 - 130.3, 0.2);
  EXPECT_NEAR(core::pad_shift(r, 1.5), 144.3 - 130.3, 0.2);
}

TEST(GripperModel, AGraspAcrossABlockTouchesItWhereThePadsAre) {
  for (const std::string name : {"franka_hand", "schunk_wsg_50", "robotiq_2f_85"}) {
    const core::GripperSpec g = hand(name);
    const core::GraspRegion r = core::grasp_region(g);
    const double width = 40.0;
    const double shift = core::pad_shift(r, width);
    const auto contacts = block_contacts(g, width, -25.0, 60.0);
    ASSERT_FALSE(contacts.empty()) << name;
    double z_lo = 1e9, z_hi = -1e9;
    for (const auto& c : contacts) {
      EXPECT_NEAR(std::abs(c.point.x()), 0.5 * width, 1e-9) << name;
      EXPECT_EQ(c.finger, c.point.x() < 0 ? 1 : 2) << name;
      z_lo = std::min(z_lo, c.point.z());
      z_hi = std::max(z_hi, c.point.z());
    }
    // the contact band is Psi_g's z range, moved along the pad path for the Robotiq
    EXPECT_NEAR(z_lo, r.z_min + shift, 1e-6) << name;
    EXPECT_NEAR(z_hi, r.z_max + shift, 1e-6) << name;
    if (name == std::string("robotiq_2f_85")) EXPECT_NEAR(shift, 12.0, 0.5) << "between 141.6 and 144.0 mm at 46.6 and 24.3 mm gaps";
  }
}

TEST(GripperModel, BoxGripperWrittenAsUrdfGivesTheBoxGrippersGrasps) {
  const core::GripperSpec box = describe::read_gripper_file(test::source_path("assets/grippers/parallel_jaw_50.json"));
  const std::string dir = test::temp_dir();
  std::ofstream(dir + "/box.urdf") << describe::box_gripper_urdf(box);
  std::ofstream(dir + "/box.json") << describe::box_gripper_file(box, "box.urdf");
  const core::GripperSpec urdf = describe::read_gripper_file(dir + "/box.json");
  ASSERT_TRUE(urdf.meshes);
  EXPECT_NEAR(urdf.max_opening, box.max_opening, 1e-9);
  EXPECT_NEAR(urdf.pad_length, box.pad_length, 1e-9);
  EXPECT_NEAR(urdf.insertion_depth, box.insertion_depth, 1e-9);

  const geom::Part part = geom::load_part(test::source_path("assets/parts/conrod/conrod.stl"), io::Units::kMillimetre);
  const core::Skeleton skeleton = io::read_skeleton(test::source_path("assets/parts/conrod/skeleton.json"));
  core::Params p;
  p.delta_d = 6.0;
  core::GraspSet a = grasp::generate_grasps(part, skeleton, box, p, {});
  core::GraspSet b = grasp::generate_grasps(part, skeleton, urdf, p, {});
  grasp::score_grasps(a, p, {});
  grasp::score_grasps(b, p, {});
  ASSERT_EQ(a.samples.size(), b.samples.size());
  ASSERT_EQ(a.contacts.size(), b.contacts.size());
  std::size_t collided = 0;
  for (std::size_t i = 0; i < a.samples.size(); ++i) {
    ASSERT_EQ(a.samples[i].status, b.samples[i].status) << "sample " << i;
    collided += a.samples[i].status == core::GraspStatus::kCollision;
    ASSERT_LT((a.samples[i].pose.matrix() - b.samples[i].pose.matrix()).cwiseAbs().maxCoeff(), 1e-9);
    const double qa = a.scores.q[i], qb = b.scores.q[i];
    if (std::isfinite(qa)) ASSERT_NEAR(qa, qb, 1e-9 * std::max(1.0, std::abs(qa))) << "sample " << i;
    ASSERT_EQ(a.scores.flags[i], b.scores.flags[i]) << "sample " << i;
  }
  EXPECT_GT(collided, a.samples.size() / 4) << "the test must exercise the collision check";
  for (std::size_t i = 0; i < a.contacts.size(); ++i) ASSERT_LT((a.contacts[i].point - b.contacts[i].point).norm(), 1e-9);
}

TEST(GripperModel, PreShapedToAnOpeningTheUrdfBoxIsTheBoxGripperOfThatOpening) {
  core::GripperSpec box = describe::read_gripper_file(test::source_path("assets/grippers/parallel_jaw_50.json"));
  const std::string dir = test::temp_dir();
  std::ofstream(dir + "/box.urdf") << describe::box_gripper_urdf(box);
  std::string file = describe::box_gripper_file(box, "box.urdf");
  file.insert(file.find("\"closing\""), "\"opening_mm\": 36.0, ");
  std::ofstream(dir + "/box.json") << file;
  const core::GripperSpec urdf = describe::read_gripper_file(dir + "/box.json");
  EXPECT_NEAR(urdf.max_opening, 36.0, 1e-9);
  box.max_opening = 36.0;
  const geom::Part part = geom::load_part(test::source_path("assets/parts/conrod/conrod.stl"), io::Units::kMillimetre);
  const core::Skeleton skeleton = io::read_skeleton(test::source_path("assets/parts/conrod/skeleton.json"));
  core::Params p;
  p.delta_d = 6.0;
  const core::GraspSet a = grasp::generate_grasps(part, skeleton, box, p, {}), b = grasp::generate_grasps(part, skeleton, urdf, p, {});
  ASSERT_EQ(a.samples.size(), b.samples.size());
  std::size_t feasible = 0;
  for (std::size_t i = 0; i < a.samples.size(); ++i) {
    ASSERT_EQ(a.samples[i].status, b.samples[i].status) << "sample " << i;
    feasible += a.samples[i].status == core::GraspStatus::kContacts;
  }
  EXPECT_GT(feasible, 100u);
  // outside the stroke: refused naming the field
  file.replace(file.find("36.0"), 4, "60.0");
  std::ofstream(dir + "/wide.json") << file;
  EXPECT_THROW(describe::read_gripper_file(dir + "/wide.json"), core::InputError);
}

TEST(GripperModel, BadChoicesAreRefusedNamingTheField) {
  const std::string dir = test::temp_dir();
  const core::GripperSpec box = describe::read_gripper_file(test::source_path("assets/grippers/parallel_jaw_50.json"));
  std::ofstream(dir + "/box.urdf") << describe::box_gripper_urdf(box);
  auto refused = [&](const std::string& from, const std::string& to, const std::string& field) {
    std::string text = describe::box_gripper_file(box, "box.urdf");
    const auto at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    std::ofstream(dir + "/bad.json") << text;
    try {
      describe::read_gripper_file(dir + "/bad.json");
      ADD_FAILURE() << "accepted " << to;
    } catch (const core::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  refused("\"finger_2\"\n", "\"finger_9\"\n", "fingers[1]");
  refused("\"closing\": \"prismatic\"", "\"closing\": \"sideways\"", "closing");
  refused("\"element\": \"pad\"", "\"element\": \"nail\"", "pads[0].element");
  refused("\"finger_1_joint\"", "\"finger_2_joint\"", "joints");  // a mimic joint is not the one that opens the hand
}

TEST(GripperModel, ALinkageHandsGraspsAreTheSameOnOneOrTwoThreads) {
  const core::GripperSpec g = hand("robotiq_2f_85");
  const geom::Part part = geom::load_part(test::source_path("assets/parts/conrod/conrod.stl"), io::Units::kMillimetre);
  const core::Skeleton skeleton = io::read_skeleton(test::source_path("assets/parts/conrod/skeleton.json"));
  core::Params p;
  p.delta_d = 6.0;
  grasp::GenerateOptions one, two;
  one.threads = 1;
  two.threads = 2;
  core::GraspSet a = grasp::generate_grasps(part, skeleton, g, p, one), b = grasp::generate_grasps(part, skeleton, g, p, two);
  grasp::score_grasps(a, p, one);
  grasp::score_grasps(b, p, two);
  ASSERT_EQ(a.contacts.size(), b.contacts.size());
  EXPECT_GT(a.feasible(), 0u);
  for (std::size_t i = 0; i < a.contacts.size(); ++i) ASSERT_TRUE(a.contacts[i].point == b.contacts[i].point);
  EXPECT_EQ(a.scores.Q, b.scores.Q);
  EXPECT_EQ(a.gripper_json, b.gripper_json);
}
