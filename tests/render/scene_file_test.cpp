// The scene reader's refusals: every wrong field, header included, is an InputError naming that field, never a
// JSON-library exception or an undefined float-to-int conversion (the fuzzer found both).
#include <gtest/gtest.h>

#include <fstream>

#include "pinch/core/error.h"
#include "pinch/render/scene.h"
#include "pinch/scene/scene_file.h"
#include "support/test_paths.h"

using namespace pinch;

namespace {
// the field named by reading TEXT as a scene, or "accepted"
std::string refused_field(const std::string& text) {
  const std::string path = test::temp_dir() + "/scene.json";
  std::ofstream(path) << text;
  try {
    scene::read_scene(path);
    return "accepted";
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.file(), path);
    return e.field();
  }
}
const std::string kHead = R"({"format": "pinch-scene", "version": 1, )";
}  // namespace

TEST(SceneFile, EveryWrongFieldIsNamed) {
  EXPECT_EQ(refused_field(kHead + R"("part": "p.stl"})"), "accepted");
  EXPECT_EQ(refused_field(R"({"format": 3, "version": 1})"), "format");
  EXPECT_EQ(refused_field(R"({"format": "pinch-scene", "version": "1"})"), "version");
  EXPECT_EQ(refused_field(R"({"format": "pinch-scene", "version": 1.5e76})"), "version");
  EXPECT_EQ(refused_field(kHead + R"("inspect": 1e30})"), "inspect");
  EXPECT_EQ(refused_field(kHead + R"("candidates": 2.5})"), "candidates");
  EXPECT_EQ(refused_field(kHead + R"("candidates": 18446744073709551615})"), "candidates");
  EXPECT_EQ(refused_field(kHead + R"("size": [1e300, 2]})"), "size");
  EXPECT_EQ(refused_field(kHead + R"("wireframe": 1})"), "wireframe");
  EXPECT_EQ(refused_field(kHead + R"("view": "sideways"})"), "view");
  EXPECT_EQ(refused_field(kHead + R"("view": "camera", "camera": {"eye": [0, 0, 1], "target": [0, 0, 0], "lens": 3}})"), "camera.lens");
  EXPECT_EQ(refused_field(kHead + R"("view": "camera", "camera": {"eye": [0, 0, 1], "target": [0, 0, 0], "fov_deg": 180}})"), "camera.fov_deg");
  EXPECT_EQ(refused_field(kHead + R"("part": 7})"), "part");
  EXPECT_EQ(refused_field(kHead + R"("part_alpha": -0.5})"), "part_alpha");
  EXPECT_EQ(refused_field(kHead + R"("background": [1, 1, 2]})"), "background");
  EXPECT_EQ(refused_field(kHead + R"("colour": "Q"})"), "colour");
}

TEST(SceneFile, RelativePathsAreTakenFromTheFilesFolder) {
  const std::string dir = test::temp_dir(), path = dir + "/scene.json";
  std::ofstream(path) << kHead + R"("part": "parts/p.stl", "skeleton": "/abs/s.json", "inspect": -2, "candidates": 4})";
  const render::Scene s = scene::read_scene(path);
  EXPECT_EQ(s.part, dir + "/parts/p.stl");
  EXPECT_EQ(s.skeleton, "/abs/s.json");
  EXPECT_EQ(s.inspect, render::kInspectBest);
  EXPECT_EQ(s.candidates, 4);
}
