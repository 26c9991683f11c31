// A pick played in the studio: the pile's best option picked as `pinch pick` picks it (same part, same outcome),
// and the frames shown move from the approach to the end.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "pinch/core/atomic_file.h"
#include "pinch/render/image.h"
#include "support/test_paths.h"

using namespace pinch;

TEST(StudioPick, ThePilesBestOptionIsPickedAsTheCommandLinePicksItAndPlayedFromTheApproach) {
  const std::string dir = test::temp_dir(), part = test::source_path("assets/parts/conrod/conrod.stl");
  const std::string gripper = test::source_path("assets/grippers/parallel_jaw_50.json");
  const std::string skel = test::source_path("assets/parts/conrod/skeleton.json");
  std::ofstream(dir + "/s.txt") << "open " << part << " mm\ngripper " << gripper << "\nskeleton " << skel << "\n"
                                << "generate\npile 1\npick\npick-time -0.5\nscreenshot " << dir << "/approach.png\n"
                                << "pick-time 100\nscreenshot " << dir << "/end.png\n";
  std::string out;
  ASSERT_EQ(test::run("PINCH_STATE_DIR=" + dir + " " + test::studio_binary() + " --script " + dir + "/s.txt --size 800x500", &out), 0) << out;
  const std::size_t at = out.find("pick: part ");
  ASSERT_NE(at, std::string::npos) << out;

  const std::string pinch = test::pinch_binary();
  std::string cli;
  ASSERT_EQ(test::run(pinch + " generate " + part + " --units mm -s " + skel + " -g " + gripper + " -o " + dir + "/g.h5", &cli), 0) << cli;
  ASSERT_EQ(test::run(pinch + " select " + dir + "/g.h5 --top 10% -o " + dir + "/top.json", &cli), 0) << cli;
  ASSERT_EQ(test::run(pinch + " pile " + part + " --units mm -s " + skel + " --seed 1 -o " + dir + "/pile.json", &cli), 0) << cli;
  ASSERT_EQ(test::run(pinch + " pick " + dir + "/pile.json --units mm -s " + skel + " --grasps " + dir + "/top.json -o " + dir + "/picks.json", &cli), 0) << cli;
  const auto p = nlohmann::json::parse(core::read_file(dir + "/picks.json"))["picks"][0];
  const std::string expected = "pick: part " + std::to_string(p["part"].get<int>()) + " " + p["outcome"].get<std::string>() + ":";
  EXPECT_EQ(out.substr(at, expected.size()), expected) << out;

  const render::Image approach = render::read_png(dir + "/approach.png"), end = render::read_png(dir + "/end.png");
  ASSERT_EQ(approach.width, 800);
  const render::ImageDiff d = render::compare_images(approach, end, 8);
  EXPECT_GT(d.differing_fraction, 0.002) << "the gripper moved from the approach to the end";
}

TEST(StudioPick, APilePlannedForHoldPicksWhatPinchPickPlannedForHoldPicks) {
  // a shared M12 screw (in metres, as its units are guessed): the paper's rating leaves few or no options on its
  // piles; the planner for hold (every robust grasp and its symmetric images, by λ, turned toward down where
  // nothing else is free) has them, and the studio picks the one pinch pick picks
  const std::string dir = test::temp_dir(), part = test::shared_path("parts/real/bolt_m12_factory.obj");
  const std::string gripper = test::source_path("assets/grippers/parallel_jaw_50.json"), skel = dir + "/s.json";
  const std::string pinch = test::pinch_binary();
  std::string cli;
  ASSERT_EQ(test::run(pinch + " suggest-skeleton " + part + " -o " + skel, &cli), 0) << cli;
  std::ofstream(dir + "/s.txt") << "open " << part << "\ngripper " << gripper << "\nskeleton " << skel << "\n"
                                << "generate\nplan-for-hold on\npile 1\npick\n";
  std::string out;
  ASSERT_EQ(test::run("PINCH_STATE_DIR=" + dir + " " + test::studio_binary() + " --script " + dir + "/s.txt --size 640x400", &out), 0) << out;
  ASSERT_NE(out.find("pile 1 planned for hold: {G} "), std::string::npos) << out;
  const std::size_t at = out.find("pick: part ");
  ASSERT_NE(at, std::string::npos) << out;

  ASSERT_EQ(test::run(pinch + " generate " + part + " -s " + skel + " -g " + gripper + " -o " + dir + "/g.h5", &cli), 0) << cli;
  ASSERT_EQ(test::run(pinch + " select " + dir + "/g.h5 --top 100% --symmetric -o " + dir + "/pool.json", &cli), 0) << cli;
  ASSERT_EQ(test::run(pinch + " pile " + part + " -s " + skel + " --seed 1 -o " + dir + "/pile.json", &cli), 0) << cli;
  ASSERT_EQ(test::run(pinch + " pick " + dir + "/pile.json -s " + skel + " --grasps " + dir +
                          "/pool.json --plan-for-hold -o " + dir + "/picks.json", &cli), 0) << cli;
  const auto p = nlohmann::json::parse(core::read_file(dir + "/picks.json"))["picks"][0];
  const std::string expected = "pick: part " + std::to_string(p["part"].get<int>()) + " " + p["outcome"].get<std::string>() + ":";
  EXPECT_EQ(out.substr(at, expected.size()), expected) << out;
}
