// Golden-free renderer checks: clear colour, triangle orientation, a glyph's position and size, depth ordering.
#include <gtest/gtest.h>

#include "pinch/core/error.h"
#include "pinch/geom/part.h"
#include "pinch/render/colour_map.h"
#include "pinch/render/renderer.h"
#include "pinch/io/grasp_selection_file.h"
#include "pinch/render/scene.h"
#include "support/render_fixtures.h"
#include "support/test_paths.h"

using namespace pinch::render;

namespace {
DrawList top_view() { return pinch::test::top_view({0.2f, 0.4f, 0.6f}); }
Image render(const DrawList& l, int w = 160, int h = 120) { return pinch::test::render_headless(l, w, h); }
MeshBatch cube_at(const Eigen::Vector3d& c, double size, const Eigen::Vector4f& colour) {
  MeshBatch m = unit_cube();
  Eigen::Matrix4f T = Eigen::Matrix4f::Identity();
  T.block<3, 3>(0, 0) *= float(size);
  T.block<3, 1>(0, 3) = c.cast<float>();
  m.instance_poses.push_back(T);
  m.instance_colours.push_back(colour);
  return m;
}
}  // namespace

TEST(Render, ClearColourFillsEveryPixel) {
  const Image img = render(top_view());
  ASSERT_EQ(img.width, 160);
  ASSERT_EQ(img.height, 120);
  for (int y = 0; y < img.height; y += 7)
    for (int x = 0; x < img.width; x += 5) {
      EXPECT_EQ(img.at(x, y)[0], 51);
      EXPECT_EQ(img.at(x, y)[1], 102);
      EXPECT_EQ(img.at(x, y)[2], 153);
    }
}

TEST(Render, TriangleInTheUpperRightQuadrantShowsThere) {
  DrawList l = top_view();
  MeshBatch m;
  for (const Eigen::Vector3f v : {Eigen::Vector3f(5, 5, 0), Eigen::Vector3f(40, 5, 0), Eigen::Vector3f(5, 40, 0)}) {
    m.positions.push_back(v);
    m.normals.push_back(Eigen::Vector3f::UnitZ());
  }
  m.instance_poses.push_back(Eigen::Matrix4f::Identity());
  m.instance_colours.push_back({1, 0, 0, 1});
  l.meshes.push_back(m);
  const Image img = render(l);
  // top right of the image centre (image y grows downwards) is red; bottom left is background
  const Eigen::Vector2d p = Renderer::project(l, {12, 12, 0}, 160, 120);
  EXPECT_GT(p.x(), 80);
  EXPECT_LT(p.y(), 60);
  EXPECT_GT(img.at(int(p.x()), int(p.y()))[0], 200);
  EXPECT_LT(img.at(int(p.x()), int(p.y()))[2], 30);
  const Eigen::Vector2d q = Renderer::project(l, {-12, -12, 0}, 160, 120);
  EXPECT_EQ(img.at(int(q.x()), int(q.y()))[2], 153);
}

TEST(Render, GlyphLandsWhereProjectedWithItsSize) {
  DrawList l = top_view();
  // a flat 10 mm square (a cube squashed to 0.01 mm), so no side faces widen its silhouette
  MeshBatch square = cube_at({20, -10, 0}, 10, {1, 1, 0, 1});
  square.instance_poses[0](2, 2) = 0.01f;
  l.meshes.push_back(square);
  const Image img = render(l, 200, 200);
  int n = 0;
  double sx = 0, sy = 0;
  int xmin = 1 << 30, xmax = -1;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x)
      if (img.at(x, y)[0] > 100 && img.at(x, y)[2] < 100) ++n, sx += x + 0.5, sy += y + 0.5, xmin = std::min(xmin, x), xmax = std::max(xmax, x);
  ASSERT_GT(n, 0);
  const Eigen::Vector2d c = Renderer::project(l, {20, -10, 0}, 200, 200);
  EXPECT_NEAR(sx / n, c.x(), 1.0);
  EXPECT_NEAR(sy / n, c.y(), 1.0);
  // 100 mm from the eye, 10 mm spans 10 / (2 · 100 · tan 30°) of the 200 pixels
  const double expected = 10.0 / (2 * 100 * std::tan(M_PI / 6)) * 200;
  EXPECT_NEAR(xmax - xmin + 1, expected, 1.5);
}

TEST(Render, NearerSurfaceWinsWhateverTheDrawOrder) {
  for (bool red_first : {true, false}) {
    DrawList l = top_view();
    MeshBatch red = cube_at({0, 0, 20}, 10, {1, 0, 0, 1}), blue = cube_at({0, 0, 0}, 20, {0, 0, 1, 1});
    if (red_first) l.meshes = {red, blue};
    else l.meshes = {blue, red};
    const Image img = render(l);
    const auto* p = img.at(80, 60);
    EXPECT_GT(p[0], 150) << red_first;
    EXPECT_LT(p[2], 50) << red_first;
  }
}

TEST(Render, QualityColoursGetLighterAlongTheMap) {
  double last = -1;
  for (int k = 0; k <= 10; ++k) {
    const Eigen::Vector3f c = quality_colour(k / 10.0);
    const double luma = 0.2126 * c.x() + 0.7152 * c.y() + 0.0722 * c.z();
    EXPECT_GT(luma, last) << k;
    last = luma;
    for (int i = 0; i < 3; ++i) EXPECT_TRUE(c[i] >= 0 && c[i] <= 1);
  }
}

TEST(Render, ThousandsOfGlyphsBecomeLineTsAndAFewStaySolid) {
  // solid T's up to kSolidGlyphLimit glyphs (two bars each); beyond it every glyph is two line segments
  auto count = [](std::size_t n) {
    SceneData d;
    d.selection.emplace();
    for (std::size_t i = 0; i < n; ++i) {
      pinch::io::SelectedGrasp g;
      g.pose.translation() = Eigen::Vector3d(double(i % 100), double(i / 100), 0);
      g.q = g.r = g.Q = 1.0 + double(i % 7);
      d.selection->grasps.push_back(g);
    }
    Scene s;
    s.legend = s.grid = false;
    const DrawList l = build_draw_list(s, d);
    std::size_t instances = 0;
    for (const auto& m : l.meshes) instances += m.instance_poses.size();
    return std::pair{instances, l.glyph_lines.points.size()};
  };
  const auto [few_solid, few_lines] = count(10);
  EXPECT_EQ(few_solid, 20u);
  EXPECT_EQ(few_lines, 0u);
  const auto [many_solid, many_lines] = count(kSolidGlyphLimit + 1);
  EXPECT_EQ(many_solid, 0u);
  EXPECT_EQ(many_lines, 4 * (kSolidGlyphLimit + 1));
}

TEST(Render, ThinnedGlyphsAreEveryKthWithTheOtherLayersUntouched) {
  DrawList l = top_view();
  for (int g = 0; g < 10; ++g)
    for (int p = 0; p < 4; ++p) {
      l.glyph_lines.points.emplace_back(float(g), float(p), 0.0f);
      l.glyph_lines.colours.emplace_back(0.1f * float(g), 0.0f, 0.0f, 1.0f);
    }
  l.lines.points = {{0, 0, 0}, {1, 1, 1}};
  l.lines.colours = {{0, 0, 0, 1}, {0, 0, 0, 1}};
  l.meshes.push_back(cube_at({0, 0, 0}, 1.0, {1, 0, 0, 1}));
  const DrawList t = thin_glyphs(l, 3);  // stride 4: glyphs 0, 4 and 8
  ASSERT_EQ(t.glyph_lines.points.size(), 12u);
  for (int k = 0; k < 3; ++k)
    for (int p = 0; p < 4; ++p) {
      EXPECT_EQ(t.glyph_lines.points[4 * k + p], l.glyph_lines.points[16 * k + p]);
      EXPECT_EQ(t.glyph_lines.colours[4 * k + p], l.glyph_lines.colours[16 * k + p]);
    }
  EXPECT_EQ(t.lines.points, l.lines.points);
  EXPECT_EQ(t.meshes.size(), 1u);
  EXPECT_GT(t.overlay.points.size(), l.overlay.points.size());  // it says that it thinned
  const DrawList same = thin_glyphs(l, 10);
  EXPECT_EQ(same.glyph_lines.points, l.glyph_lines.points);
  EXPECT_EQ(same.overlay.points.size(), l.overlay.points.size());
}

TEST(Render, AKeptSceneIsTheDrawnOneAndStaysUntilRedrawn) {
  DrawList red = top_view(), green = top_view();
  red.meshes.push_back(cube_at({0, 0, 0}, 20.0, {1, 0, 0, 1}));
  green.meshes.push_back(cube_at({10, 0, 0}, 20.0, {0, 1, 0, 1}));
  auto ctx = make_osmesa_context(160, 120);
  Renderer r(*ctx);
  r.draw(red);
  const Image direct = r.read_pixels();
  r.draw_kept(red, true);
  EXPECT_EQ(r.read_pixels().rgba, direct.rgba);
  r.draw_kept(green, false);  // not redrawn: the red scene's image again
  EXPECT_EQ(r.read_pixels().rgba, direct.rgba);
  r.draw_kept(green, true);
  r.draw(green);
  const Image green_direct = r.read_pixels();
  r.draw_kept(green, false);
  EXPECT_EQ(r.read_pixels().rgba, green_direct.rgba);
  EXPECT_NE(green_direct.rgba, direct.rgba);
}

TEST(Render, ARatedPileShowsItsOptionsNumberedAndTheFirstOptionsGripper) {
  SceneData d;
  d.part = pinch::geom::make_part(pinch::test::box_mesh({0, 0, 0}, {60, 20, 10}), "bar");
  d.pile.emplace();
  for (double y : {0.0, 30.0, 60.0}) d.pile->poses.push_back(Eigen::Isometry3d(Eigen::Translation3d(0, y, 5)));
  Scene s;
  s.grid = s.legend = false;
  const DrawList plain = build_draw_list(s, d);
  EXPECT_TRUE(plain.labels.empty());
  d.pile_options = pinch::core::PileOptions{{2, -1, 1}, d.pile->poses[2]};
  const DrawList rated = build_draw_list(s, d);
  ASSERT_EQ(rated.labels.size(), 2u);
  EXPECT_EQ(rated.labels[0].text, "1");  // option order, whatever the pile order
  EXPECT_TRUE(rated.labels[0].at.isApprox(Eigen::Vector3d(0, 60, 30)));
  EXPECT_EQ(rated.labels[1].text, "2");
  const MeshBatch& parts = rated.meshes.front();
  ASSERT_EQ(parts.instance_colours.size(), 3u);
  EXPECT_TRUE(parts.instance_colours[1].head<3>().isApprox(colours::kEliminated));  // eliminated
  EXPECT_TRUE(parts.instance_colours[2].head<3>().isApprox(quality_colour(0.95)));                // the first option
  // the open gripper's solids join the instanced cubes
  EXPECT_EQ(rated.meshes.size(), plain.meshes.size() + 1);
  d.pile_options->rank.pop_back();
  EXPECT_THROW(build_draw_list(s, d), pinch::core::InputError);
}
