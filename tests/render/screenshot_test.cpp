// Screenshot regression: fixed scenes rendered headless against the references in screenshots/.
// To update them after an intended change: PINCH_UPDATE_SCREENSHOTS=1 build/tests/pinch_tests --gtest_filter='Screenshot*'
// (refused under CI=true).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "pinch/io/grasp_selection_file.h"
#include "pinch/io/json_files.h"
#include "pinch/render/renderer.h"
#include "pinch/render/scene.h"
#include "pinch/scene/scene_file.h"
#include "support/test_paths.h"

using namespace pinch;

namespace {
constexpr int kChannelTolerance = 8;        // llvmpipe versions differ by a few levels at edges
constexpr double kAllowedFraction = 0.005;  // of pixels beyond the tolerance

void check_screenshot(const std::string& name, const render::Scene& scene) {
  const render::DrawList list = scene::load_and_build(scene);
  auto ctx = render::make_osmesa_context(scene.width, scene.height);
  render::Renderer r(*ctx);
  r.draw(list);
  const render::Image actual = r.read_pixels();
  const std::string reference = test::source_path("screenshots/" + name + ".png");
  if (std::getenv("PINCH_UPDATE_SCREENSHOTS")) {
    const char* ci = std::getenv("CI");
    ASSERT_FALSE(ci && std::string(ci) == "true") << "refusing to update reference screenshots under CI=true";
    render::write_png(reference, actual);
    GTEST_SKIP() << "updated " << reference;
  }
  ASSERT_TRUE(std::filesystem::exists(reference)) << reference << " is missing";
  const render::Image expected = render::read_png(reference);
  const render::ImageDiff d = render::compare_images(actual, expected, kChannelTolerance);
  const std::string out = test::temp_dir() + "/" + name;
  if (!d.same_size || d.differing_fraction > kAllowedFraction) {
    render::write_png(out + ".actual.png", actual);
    if (d.same_size) render::write_png(out + ".diff.png", d.difference);
  }
  ASSERT_TRUE(d.same_size) << name << ": " << actual.width << "x" << actual.height << " against " << expected.width << "x"
                           << expected.height;
  EXPECT_LE(d.differing_fraction, kAllowedFraction)
      << name << ": " << d.differing_fraction * 100 << " % of pixels differ by more than " << kChannelTolerance
      << " (PSNR " << d.psnr_db << " dB, max " << d.max_channel_difference << "); see " << out << ".actual.png and .diff.png";
}

render::Scene conrod_scene() {
  render::Scene s;
  s.width = 480;
  s.height = 270;
  s.part = test::source_path("assets/parts/conrod/conrod.stl");
  s.units = "mm";
  s.skeleton = test::source_path("assets/parts/conrod/skeleton.json");
  return s;
}
}  // namespace

TEST(Screenshot, ConrodSeeThroughWithSkeletonIso) {
  render::Scene s = conrod_scene();
  s.part_alpha = 0.35;
  check_screenshot("conrod_skeleton_iso", s);
}

TEST(Screenshot, ConrodWireframeTop) {
  render::Scene s = conrod_scene();
  s.view = render::ViewDirection::kTop;
  s.wireframe = true;
  s.skeleton.clear();
  check_screenshot("conrod_wireframe_top", s);
}

TEST(Screenshot, ComparisonCatchesAChangedCamera) {
  // the check itself: the same scene seen from the front is far from the iso reference
  render::Scene s = conrod_scene();
  s.part_alpha = 0.35;
  s.view = render::ViewDirection::kFront;
  const render::DrawList list = scene::load_and_build(s);
  auto ctx = render::make_osmesa_context(s.width, s.height);
  render::Renderer r(*ctx);
  r.draw(list);
  const render::Image expected = render::read_png(test::source_path("screenshots/conrod_skeleton_iso.png"));
  const render::ImageDiff d = render::compare_images(r.read_pixels(), expected, kChannelTolerance);
  ASSERT_TRUE(d.same_size);
  EXPECT_GT(d.differing_fraction, 0.05);
  EXPECT_LT(d.psnr_db, 25.0);
}

TEST(Screenshot, SceneFileRoundTrip) {
  render::Scene s = conrod_scene();
  s.view = render::ViewDirection::kCamera;
  s.camera = render::Camera{{200, -150, 120}, {0, 60, 0}, {0, 0, 1}, 40};
  s.part_alpha = 0.5;
  const std::string path = test::temp_dir() + "/scene.json";
  scene::write_scene(path, s);
  const render::Scene t = scene::read_scene(path);
  EXPECT_EQ(t.part, s.part);
  EXPECT_EQ(t.skeleton, s.skeleton);
  EXPECT_EQ(t.width, 480);
  ASSERT_TRUE(t.camera.has_value());
  EXPECT_NEAR((t.camera->eye - s.camera->eye).norm(), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(t.part_alpha, 0.5);
  EXPECT_EQ(t.view, render::ViewDirection::kCamera);
}

TEST(Screenshot, RenderCommandWritesAPngAndRefusesBadInput) {
  const std::string dir = test::temp_dir(), png = dir + "/part.png";
  std::string out;
  ASSERT_EQ(test::run(test::pinch_binary() + " render --part " + test::source_path("assets/parts/conrod/conrod.stl") +
                          " --units mm --size 320x200 --view front -o " + png + " --save-scene " + dir + "/s.json", &out), 0) << out;
  const render::Image img = render::read_png(png);
  EXPECT_EQ(img.width, 320);
  EXPECT_EQ(img.height, 200);
  // the saved scene renders the same picture again
  ASSERT_EQ(test::run(test::pinch_binary() + " render " + dir + "/s.json -o " + dir + "/again.png", &out), 0) << out;
  EXPECT_EQ(render::compare_images(render::read_png(dir + "/again.png"), img, 0).max_channel_difference, 0);
  // bad input: one line naming the field, non-zero exit, no output file
  for (const std::string& bad : {" --part /nonexistent.stl -o " + dir + "/x.png", " --part " + png + " --size 12 -o " + dir + "/x.png",
                                 " " + png + " -o " + dir + "/x.png"}) {
    EXPECT_NE(test::run(test::pinch_binary() + " render" + bad, &out), 0) << bad;
    EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1) << out;
    EXPECT_FALSE(std::filesystem::exists(dir + "/x.png")) << bad;
  }
}

TEST(Screenshot, GraspFilesAreDrawnAsGlyphsSizedByQuality) {
  // two grasps of a hand-written set: Q 1 (yellow, 12 mm) and Q 0.1 (violet, 3.9 mm), pinching along x, approach -z
  io::GraspSelection set;
  set.gripper_json = io::gripper_to_json(core::GripperSpec{});
  for (const auto& [x, Q] : {std::pair{-20.0, 1.0}, std::pair{20.0, 0.1}}) {
    io::SelectedGrasp g;
    g.pose = Eigen::Translation3d(x, 0, 0) * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX());
    g.q = g.Q = Q;
    set.grasps.push_back(g);
  }
  const std::string dir = test::temp_dir(), path = dir + "/set.json";
  io::write_grasp_selection(path, set);
  render::Scene s;
  s.width = 400;
  s.height = 200;
  s.view = render::ViewDirection::kTop;
  s.grasps = path;
  s.grid = false;
  s.legend = false;
  const render::DrawList list = scene::load_and_build(s);
  auto ctx = render::make_osmesa_context(s.width, s.height);
  render::Renderer r(*ctx);
  r.draw(list);
  const render::Image img = r.read_pixels();
  // count non-background pixels left and right of the centre: the Q = 1 glyph is the bigger one
  int left = 0, right = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x)
      if (img.at(x, y)[0] < 250 || img.at(x, y)[2] < 250) (x < img.width / 2 ? left : right)++;
  EXPECT_GT(left, 0);
  EXPECT_GT(right, 0);
  EXPECT_GT(left, 2 * right) << "glyph area grows with Q";
  // the best glyph's bar (4 mm along the pinching direction from the grasp point, clear of the stem that points at
  // the camera) is drawn in the map's top colour (yellow: red and green high, blue low)
  const Eigen::Vector2d c = render::Renderer::project(list, {-16, 0, 0}, s.width, s.height);
  const auto* p = img.at(int(c.x()), int(c.y()));
  EXPECT_GT(p[0], 150);
  EXPECT_GT(p[1], 150);
  EXPECT_LT(p[2], 120);
}
