// The real GLFW window under a display (Xvfb in CI): it draws the same scene as OSMesa, within the screenshot tolerance.
#include <gtest/gtest.h>

#include <cstdlib>

#include "pinch/render/renderer.h"
#include "pinch/render/scene.h"
#include "pinch/scene/scene_file.h"
#include "support/test_paths.h"

using namespace pinch;

TEST(Window, GlfwWindowDrawsWhatOsmesaDraws) {
  if (!test::has_display()) GTEST_SKIP() << "no DISPLAY";
  render::Scene s;
  s.width = 480;
  s.height = 270;
  s.part = test::source_path("assets/parts/conrod/conrod.stl");
  s.units = "mm";
  s.skeleton = test::source_path("assets/parts/conrod/skeleton.json");
  s.part_alpha = 0.35;
  const render::DrawList list = scene::load_and_build(s);
  render::Image off, window;
  {
    auto ctx = render::make_osmesa_context(s.width, s.height);
    render::Renderer r(*ctx);
    r.draw(list);
    off = r.read_pixels();
  }
  {
    auto ctx = render::make_glfw_context(s.width, s.height, "pinch window test");
    ASSERT_EQ(ctx->width(), s.width);
    ASSERT_EQ(ctx->height(), s.height);
    render::Renderer r(*ctx);
    r.draw(list);
    window = r.read_pixels();
    // the studio's path: through the kept off-screen image, drawn, then only copied again
    r.draw_kept(list, true);
    EXPECT_EQ(r.read_pixels().rgba, window.rgba);
    r.draw_kept(render::DrawList{}, false);
    EXPECT_EQ(r.read_pixels().rgba, window.rgba);
  }
  const render::ImageDiff d = render::compare_images(window, off, 8);
  ASSERT_TRUE(d.same_size);
  EXPECT_LT(d.differing_fraction, 0.005) << "PSNR " << d.psnr_db << " dB";
  // and the picture is not blank: the part covers a good share of it
  int ink = 0;
  for (int y = 0; y < window.height; ++y)
    for (int x = 0; x < window.width; ++x) ink += window.at(x, y)[0] < 235;
  EXPECT_GT(ink, window.width * window.height / 20);
}
