// The sensed view in the studio: the pile seen by the depth camera, its estimates drawn over the true parts (green
// where within 2 mm and 2°) and its cloud, as the command line senses it.
#include <gtest/gtest.h>

#include <fstream>

#include "pinch/render/image.h"
#include "pinch/sensing/sensed_figures.h"
#include "support/test_paths.h"

using namespace pinch;

namespace {
// pixels close to the good estimate's colour blended over the part's grey
int greenish(const render::Image& img) {
  int n = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const std::uint8_t* p = img.at(x, y);
      n += p[1] > p[0] + 40 && p[1] > p[2] + 20;
    }
  return n;
}
}  // namespace

TEST(StudioSensed, ThePileSeenByTheCameraShowsItsEstimatesAndItsCloudAsTheCommandLineSensesIt) {
  const std::string dir = test::temp_dir(), part = test::source_path("assets/parts/conrod/conrod.stl");
  const std::string cam = test::source_path("assets/cameras/d435_overhead.json");
  std::ofstream(dir + "/s.txt") << "open " << part << " mm\ngripper " << test::source_path("assets/grippers/parallel_jaw_50.json")
                                << "\nskeleton " << test::source_path("assets/parts/conrod/skeleton.json") << "\ngenerate\npile 1\n"
                                << "sense " << cam << " none estimates\nscreenshot " << dir << "/estimates.png\n"
                                << "sense " << cam << " none truth\nscreenshot " << dir << "/truth.png\n"
                                << "sense " << cam << " none cloud\nscreenshot " << dir << "/cloud.png\n"
                                << "sense " << cam << " kinect\n";
  std::string out;
  // the last line's unknown noise model fails the script, after the three views
  EXPECT_NE(test::run("PINCH_STATE_DIR=" + dir + " " + test::studio_binary() + " --script " + dir + "/s.txt --size 800x500", &out), 0);
  EXPECT_NE(out.find("unknown noise model \"kinect\""), std::string::npos) << out;
  const std::size_t at = out.find("sensed: ");
  ASSERT_NE(at, std::string::npos) << out;
  // the studio's pile 1 is the command line's pile --seed 1: the same estimates
  std::string cli;
  const std::string pinch = test::pinch_binary();
  ASSERT_EQ(test::run(pinch + " pile " + part + " --units mm -s " + test::source_path("assets/parts/conrod/skeleton.json") +
                          " --seed 1 -o " + dir + "/pile.json", &cli), 0) << cli;
  ASSERT_EQ(test::run(pinch + " sense " + dir + "/pile.json --units mm --camera " + cam, &cli), 0) << cli;
  const std::size_t estimated = out.find(" parts estimated", at);
  ASSERT_NE(estimated, std::string::npos);
  const std::string n = out.substr(at + 8, estimated - at - 8);
  EXPECT_NE(cli.find(n + " estimates accepted"), std::string::npos) << cli << "\nstudio: " << n;
  const render::Image est = render::read_png(dir + "/estimates.png"), truth = render::read_png(dir + "/truth.png");
  EXPECT_GT(greenish(est), 2000) << "the estimates are drawn";
  EXPECT_GT(render::compare_images(est, truth, 8).differing_fraction, 0.02) << "the true pile's view is the rated pile";
  EXPECT_GT(render::compare_images(render::read_png(dir + "/cloud.png"), truth, 8).differing_fraction, 0.02);
}
