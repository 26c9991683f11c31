// pinch-studio with a real hand: the gripper panel's file opened by script, the grasps generated with it equal
// to `pinch generate -g` with the same file, the hand's meshes drawn at the inspected grasp, and a session that
// keeps the described gripper.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "pinch/io/grasp_db.h"
#include "pinch/render/image.h"
#include "support/test_paths.h"

using namespace pinch;

TEST(StudioGripper, ARealHandFromItsFileGeneratesTheCommandLinesGraspsAndIsDrawnAtTheInspectedGrasp) {
  const std::string dir = test::temp_dir(), part = test::source_path("assets/parts/conrod/conrod.stl");
  const std::string skel = test::source_path("assets/parts/conrod/skeleton.json");
  const std::string hand = test::source_path("assets/grippers/franka_hand.json");
  const std::string env = "PINCH_STATE_DIR=" + dir + "/state ";
  std::ofstream(dir + "/s.txt") << "open " << part << " mm\nskeleton " << skel << "\ngripper " << hand << "\n"
                                << "generate\nmode inspect\ninspect-best\nview iso\nscreenshot " << dir << "/hand.png\n"
                                << "save-session " << dir << "/s.pinch.json\ngripper box\nscreenshot " << dir << "/box.png\n";
  std::string out;
  ASSERT_EQ(test::run(env + test::studio_binary() + " --script " + dir + "/s.txt --size 800x500", &out), 0) << out;
  std::string cli;
  ASSERT_EQ(test::run(test::pinch_binary() + " generate " + part + " --units mm -s " + skel + " -g " + hand + " -o " +
                          dir + "/g.h5", &cli), 0) << cli;
  const core::GraspSet studio = io::read_grasp_db(dir + "/s.pinch.json.h5"), command = io::read_grasp_db(dir + "/g.h5");
  ASSERT_EQ(studio.samples.size(), command.samples.size());
  for (std::size_t i = 0; i < studio.samples.size(); ++i) {
    ASSERT_EQ(studio.samples[i].status, command.samples[i].status) << i;
    ASSERT_EQ(studio.scores.flags[i], command.scores.flags[i]) << i;
  }
  EXPECT_EQ(studio.scores.Q, command.scores.Q);
  // the recorded gripper is the hand, whole: its description, what was derived, the description's hash
  const auto g = nlohmann::json::parse(studio.gripper_json);
  EXPECT_EQ(g["version"], 2);
  EXPECT_NE(g["description"].get<std::string>().find("franka_hand/robots/hand.urdf.xacro"), std::string::npos);
  EXPECT_EQ(g["derived"]["description_sha256"].get<std::string>().size(), 64u);
  EXPECT_EQ(studio.gripper_json, command.gripper_json);
  // the same view with the box gripper at the inspected grasp instead of the hand's meshes
  const render::ImageDiff d = render::compare_images(render::read_png(dir + "/hand.png"), render::read_png(dir + "/box.png"), 8);
  EXPECT_GT(d.differing_fraction, 0.01) << "the hand's meshes are not drawn";
  // the session comes back with the described hand
  std::ofstream(dir + "/b.txt") << "load-session " << dir << "/s.pinch.json\nset delta_d 12\ngenerate\nsave-session " << dir
                                << "/b.pinch.json\n";
  ASSERT_EQ(test::run(env + test::studio_binary() + " --script " + dir + "/b.txt", &out), 0) << out;
  EXPECT_EQ(io::read_grasp_db(dir + "/b.pinch.json.h5").gripper_json, studio.gripper_json);
}
