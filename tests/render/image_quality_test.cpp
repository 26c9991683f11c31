// The full-quality image: multisampled edges and the overhead light's soft shadows, each against the fast image of
// the same list (no anti-aliasing, no shadows) that the studio draws while the view moves.
#include <gtest/gtest.h>

#include <set>

#include "pinch/render/renderer.h"
#include "support/render_fixtures.h"

using namespace pinch::render;

namespace {
DrawList top_view() { return pinch::test::top_view({1, 1, 1}); }
Image render(const DrawList& l, Renderer::Quality q) { return pinch::test::render_headless(l, 160, 120, q); }
// a black triangle with a slanted edge: aliased, its edge pixels are either black or white
DrawList slanted_triangle() {
  DrawList l = top_view();
  MeshBatch m;
  for (const Eigen::Vector3f v : {Eigen::Vector3f(-30, -25, 0), Eigen::Vector3f(30, -20, 0), Eigen::Vector3f(-25, 25, 0)}) {
    m.positions.push_back(v);
    m.normals.push_back(Eigen::Vector3f::UnitZ());
  }
  m.instance_poses.push_back(Eigen::Matrix4f::Identity());
  m.instance_colours.push_back({0, 0, 0, 1});
  m.lit = false;
  l.meshes.push_back(m);
  return l;
}
std::set<int> red_levels(const Image& img) {
  std::set<int> levels;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) levels.insert(img.at(x, y)[0]);
  return levels;
}
// a white ground square at z = 0 and a cube floating 30 mm above its centre
DrawList cube_over_ground(bool cube_casts) {
  DrawList l = top_view();
  l.camera.eye = {0, 0, 150};
  MeshBatch ground;
  for (const auto& [x, y] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, -1}, {1, 1}, {-1, 1}}) {
    ground.positions.emplace_back(60.0f * x, 60.0f * y, 0.0f);
    ground.normals.emplace_back(0.0f, 0.0f, 1.0f);
  }
  ground.instance_poses.push_back(Eigen::Matrix4f::Identity());
  ground.instance_colours.push_back({1, 1, 1, 1});
  ground.lit = false, ground.casts_shadow = false, ground.receives_shadow = true;
  MeshBatch cube = unit_cube();
  Eigen::Matrix4f T = Eigen::Matrix4f::Identity();
  T.block<3, 3>(0, 0) *= 16.0f;
  T.block<3, 1>(0, 3) = Eigen::Vector3f(0, 0, 38);  // high enough that its shadow shows beside it from above
  cube.instance_poses.push_back(T);
  cube.instance_colours.push_back({0.2f, 0.2f, 0.8f, 1});
  cube.casts_shadow = cube_casts;
  l.meshes = {ground, cube};
  return l;
}
}  // namespace

TEST(ImageQuality, FullQualityEdgesAreAntiAliasedAndFastOnesAreNot) {
  const std::set<int> fast = red_levels(render(slanted_triangle(), Renderer::Quality::kFast));
  EXPECT_EQ(fast, (std::set<int>{0, 255})) << "without multisampling a pixel is in or out";
  const std::set<int> full = red_levels(render(slanted_triangle(), Renderer::Quality::kFull));
  // 4 samples a pixel: edge pixels take the shares 1/4, 2/4 and 3/4 of black
  EXPECT_GE(full.size(), 4u);
  for (int v : full) EXPECT_TRUE(v == 0 || v == 255 || (v > 40 && v < 215)) << v;
}

TEST(ImageQuality, AFloatingCubeCastsASoftShadowOnTheGroundAndOnlyWhenItCasts) {
  const Image lit = render(cube_over_ground(true), Renderer::Quality::kFull);
  const Image fast = render(cube_over_ground(true), Renderer::Quality::kFast);
  const Image none = render(cube_over_ground(false), Renderer::Quality::kFull);
  // the light comes from +z tilted towards -y and +x (renderer.cpp), so the cube's shadow falls towards +y, -x of
  // it: find the darkest ground pixel and check its depth against kShadowStrength
  int darkest = 255;
  for (int y = 0; y < lit.height; ++y)
    for (int x = 0; x < lit.width; ++x) {
      const auto* p = lit.at(x, y);
      if (p[0] == p[2]) darkest = std::min<int>(darkest, p[0]);  // grey: ground, not the blue cube
    }
  EXPECT_NEAR(darkest, 255 * (1 - kShadowStrength), 6) << "a full shadow darkens the ground by kShadowStrength";
  int shadowed_fast = 0, shadowed_none = 0, soft = 0;
  for (int y = 0; y < lit.height; ++y)
    for (int x = 0; x < lit.width; ++x) {
      shadowed_fast += fast.at(x, y)[0] == fast.at(x, y)[2] && fast.at(x, y)[0] < 250;
      shadowed_none += none.at(x, y)[0] == none.at(x, y)[2] && none.at(x, y)[0] < 250;
      const int v = lit.at(x, y)[0];
      soft += lit.at(x, y)[0] == lit.at(x, y)[2] && v > darkest + 20 && v < 235;  // the penumbra
    }
  EXPECT_EQ(shadowed_fast, 0) << "the fast image has no shadows";
  EXPECT_EQ(shadowed_none, 0) << "a batch that does not cast leaves no shadow";
  EXPECT_GT(soft, 20) << "the shadow's edge is soft, not a step";
}
