// The three real hands of ../shared/grippers/real read from their makers' files (xacro, SDF): links, joints, limits
// and the opening their kinematics give, against SOURCES.md's figures; and our xacro expander's expressions.
#include <gtest/gtest.h>

#include <cmath>

#include "xacro_expression.h"
#include "pinch/core/error.h"
#include "pinch/describe/gripper_description.h"
#include "support/test_paths.h"

using namespace pinch;
using describe::DescribedJoint;

namespace {
std::string real(const std::string& p) { return test::shared_path("grippers/real/" + p); }
}  // namespace

TEST(XacroExpression, PythonsArithmeticComparisonsAndTheNumbersXacroWrites) {
  auto eval = [](const std::string& e) {
    return describe::evaluate_xacro_expression(e, [](const std::string& n) -> std::optional<describe::XacroValue> {
      if (n == "reflect") return describe::XacroValue{-1.0};
      if (n == "prefix") return describe::XacroValue{std::string("left_")};
      if (n == "connected_to") return describe::XacroValue{std::string("")};
      return std::nullopt;
    });
  };
  EXPECT_EQ(eval("pi").str(), "3.141592653589793");
  EXPECT_NEAR(eval("(1 + reflect) * pi / 2").number(), 0.0, 1e-15);
  EXPECT_NEAR(eval("(reflect - 1) * pi / 2").number(), -M_PI, 1e-15);
  EXPECT_NEAR(eval("reflect * -0.0127").number(), 0.0127, 1e-15);
  EXPECT_NEAR(eval("pi / 2 + .725").number(), M_PI / 2 + 0.725, 1e-15);
  EXPECT_EQ(eval("2 ** 3 - 1").str(), "7");
  EXPECT_EQ(eval("-2 ** 2").str(), "-4") << "Python: the power binds tighter than the minus";
  EXPECT_TRUE(eval("connected_to == ''").truthy());
  EXPECT_FALSE(eval("not connected_to == ''").truthy());
  EXPECT_EQ(eval("prefix + 'finger'").str(), "left_finger");
  EXPECT_NEAR(eval("radians(180)").number(), M_PI, 1e-15);
  EXPECT_THROW(eval("undefined_name + 1"), std::runtime_error);
  EXPECT_THROW(eval("1 / 0"), std::runtime_error);
  EXPECT_THROW(eval("(1 + 2"), std::runtime_error);
}

TEST(GripperDescription, TheFrankaHandFromItsXacroOpensEightyMillimetresAtTheFingersLimits) {
  const auto d = describe::read_gripper_description(real("franka_hand/robots/hand.urdf.xacro"),
                                                    {{"franka_description", real("franka_hand")}});
  EXPECT_EQ(d.format, "urdf");
  EXPECT_EQ(d.root, "panda_hand");
  ASSERT_NE(d.link("panda_leftfinger"), nullptr);
  ASSERT_EQ(d.link("panda_leftfinger")->collisions.size(), 1u);
  EXPECT_NE(d.link("panda_leftfinger")->collisions[0].mesh.find("meshes/collision/finger.stl"), std::string::npos);
  const DescribedJoint* j1 = d.joint("panda_finger_joint1");
  const DescribedJoint* j2 = d.joint("panda_finger_joint2");
  ASSERT_TRUE(j1 && j2);
  EXPECT_EQ(j1->type, DescribedJoint::Type::kPrismatic);
  EXPECT_NEAR(j1->upper, 40.0, 1e-9) << "0.04 m";
  EXPECT_NEAR(j1->parent_T_joint.translation().z(), 58.4, 1e-9);
  ASSERT_TRUE(j2->mimic);
  EXPECT_EQ(j2->mimic->joint, "panda_finger_joint1");
  // the fingers' inner faces lie at finger y = 0: the gap is the distance between the finger frames along y
  const auto open = d.link_poses({{"panda_finger_joint1", 40.0}});
  EXPECT_NEAR((open.at("panda_leftfinger").translation() - open.at("panda_rightfinger").translation()).norm(), 80.0, 1e-9);
  const auto closed = d.link_poses({{"panda_finger_joint1", 0.0}});
  EXPECT_NEAR((closed.at("panda_leftfinger").translation() - closed.at("panda_rightfinger").translation()).norm(), 0.0, 1e-9);
  EXPECT_THROW(d.link_poses({{"panda_finger_joint1", 41.0}}), core::InputError) << "past the limit";
}

TEST(GripperDescription, TheSchunkWsgFromItsSdfOpensAHundredAndFifteenMillimetresBetweenItsTips) {
  const auto d = describe::read_gripper_description(real("schunk_wsg_50/sdf/schunk_wsg_50_with_tip.sdf"),
                                                    {{"drake_models/wsg_50_description", real("schunk_wsg_50")}});
  EXPECT_EQ(d.format, "sdf");
  EXPECT_EQ(d.root, "body");
  const DescribedJoint* left = d.joint("left_finger_sliding_joint");
  const DescribedJoint* right = d.joint("right_finger_sliding_joint");
  ASSERT_TRUE(left && right);
  EXPECT_EQ(left->type, DescribedJoint::Type::kPrismatic);
  EXPECT_FALSE(left->mimic) << "two independent jaws";
  EXPECT_NEAR(left->lower, -55.0, 1e-9);
  EXPECT_NEAR(right->upper, 55.0, 1e-9);
  // the tips' contact faces are at finger x = -9 mm
  auto gap = [&](double ql, double qr) {
    const auto p = d.link_poses({{"left_finger_sliding_joint", ql}, {"right_finger_sliding_joint", qr}});
    const Eigen::Vector3d face(-9, 30, 0);
    return (p.at("right_finger") * face - p.at("left_finger") * face).norm();
  };
  EXPECT_NEAR(gap(0, 0), 5.0, 1e-6);
  EXPECT_NEAR(gap(-55, 55), 115.0, 1e-6);
  // the visual meshes (the SDF's collisions are boxes) resolve through the package map
  ASSERT_FALSE(d.link("right_finger")->visuals.empty());
  EXPECT_NE(d.link("right_finger")->visuals[0].mesh.find("finger_with_tip.obj"), std::string::npos);
  int boxes = 0, spheres = 0;
  for (const auto& c : d.link("right_finger")->collisions)
    boxes += c.kind == describe::LinkGeometry::Kind::kBox, spheres += c.kind == describe::LinkGeometry::Kind::kSphere;
  EXPECT_EQ(boxes, 1) << "the finger's collision is a box";
  EXPECT_EQ(spheres, 4) << "and four 1 mm spheres on the tip";
}

TEST(GripperDescription, TheRobotiqLinkageKeepsItsPadsParallelAndMovesThemAlongTheApproach) {
  const auto d = describe::read_gripper_description(real("robotiq_2f_85/urdf/robotiq_arg2f_85_model.xacro"),
                                                    {{"robotiq_2f_85_gripper_visualization", real("robotiq_2f_85")}});
  EXPECT_EQ(d.root, "robotiq_arg2f_base_link");
  const DescribedJoint* knuckle = d.joint("finger_joint");
  ASSERT_NE(knuckle, nullptr);
  EXPECT_EQ(knuckle->type, DescribedJoint::Type::kRevolute);
  EXPECT_NEAR(knuckle->upper, 0.8, 1e-12);
  ASSERT_TRUE(d.joint("left_inner_finger_joint")->mimic);
  EXPECT_DOUBLE_EQ(d.joint("left_inner_finger_joint")->mimic->multiplier, -1.0);
  // the finger DAEs are in millimetres: the URDF's 0.001 scale, kept with the mesh
  const auto& finger = d.link("left_outer_finger")->collisions.at(0);
  EXPECT_NEAR(finger.scale.x(), 0.001, 1e-12);
  // SOURCES.md's forward kinematics: pad inner-face gap and pad centre height at q = 0 and 0.8 rad
  auto pads = [&](double q) {
    const auto p = d.link_poses({{"finger_joint", q}});
    const Eigen::Vector3d l = p.at("left_inner_finger_pad").translation(), r = p.at("right_inner_finger_pad").translation();
    const double thickness = d.link("left_inner_finger_pad")->collisions.at(0).size.y();
    return std::pair{(l - r).norm() - thickness, 0.5 * (l.z() + r.z())};
  };
  const auto [gap0, z0] = pads(0.0);
  EXPECT_NEAR(gap0, 86.0, 0.1);
  EXPECT_NEAR(z0, 130.3, 0.1);
  const auto [gap8, z8] = pads(0.8);
  EXPECT_NEAR(gap8, 1.5, 0.1);
  EXPECT_NEAR(z8, 144.3, 0.1);
  const auto p = d.link_poses({{"finger_joint", 0.4}});
  EXPECT_GT(p.at("left_inner_finger_pad").linear().col(2).dot(p.at("right_inner_finger_pad").linear().col(2)), 1 - 1e-9)
      << "parallel pads";
}

TEST(GripperDescription, BadDescriptionsAreRefusedInOneLineNamingTheFileAndTheElement) {
  const std::pair<const char*, const char*> cases[] = {
      {"undefined_link.urdf", "joint j: names the link 'finger', which is not defined"},
      {"loop.urdf", "joint cb: gives the link 'b' a second parent: a loop"},
      {"nan_origin.urdf", "joint slide origin xyz"},
      {"missing_mesh.urdf", "link a collision mesh no_such_palm.stl: no such file"},
      {"unknown_package.urdf", "package 'vendor_description' is not in the package map"},
      {"unknown_macro.xacro", "no macro or xacro element 'finger'"},
      {"recursive.xacro", "a macro or include that calls itself"},
      {"truncated.sdf", "truncated.sdf: sdf:"},
      {"doubling.xacro", "expands to more than 200000 elements"},
  };
  for (const auto& [file, expected] : cases) {
    SCOPED_TRACE(file);
    const std::string path = test::source_path(std::string("tests/data/bad/description/") + file);
    try {
      describe::read_gripper_description(path, {});
      ADD_FAILURE() << "accepted";
    } catch (const core::InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(file), std::string::npos) << what;
      EXPECT_NE(what.find(expected), std::string::npos) << what;
      EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    }
  }
}
