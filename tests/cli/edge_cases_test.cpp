// Geometric edge cases through the pinch program: each gets a clear answer, never a crash or a hang.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "pinch/io/json_files.h"
#include "pinch/io/stl_writer.h"
#include "support/test_paths.h"

using namespace pinch;

namespace {
const std::string kGripper = test::source_path("assets/grippers/parallel_jaw_50.json");

// a closed box whose every face is an n x n grid of quads: 12 n^2 triangles, shared vertices
core::Mesh fine_box(const Eigen::Vector3d& size, int n) {
  core::Mesh m;
  const Eigen::Vector3d h = size / 2;
  for (int axis = 0; axis < 3; ++axis)
    for (double side : {-1.0, 1.0}) {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      const int base = static_cast<int>(m.vertices.size());
      for (int i = 0; i <= n; ++i)
        for (int j = 0; j <= n; ++j) {
          Eigen::Vector3d p;
          p[axis] = side * h[axis];
          p[u] = -h[u] + size[u] * i / n;
          p[v] = -h[v] + size[v] * j / n;
          m.vertices.push_back(p);
        }
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          const int a = base + i * (n + 1) + j, b = a + n + 1, c = b + 1, d = a + 1;
          if (side > 0) m.triangles.emplace_back(a, b, c), m.triangles.emplace_back(a, c, d);
          else m.triangles.emplace_back(a, c, b), m.triangles.emplace_back(a, d, c);
        }
    }
  return m;
}
std::string bar_skeleton(const std::string& path, double half_length) {
  core::Skeleton s;
  s.nodes = {{-half_length, 0, 0}, {half_length, 0, 0}};
  s.segments = {{0, 1}};
  io::write_skeleton(path, s);
  return path;
}
int run(const std::string& args, std::string* out) { return test::run(test::pinch_binary() + " " + args, out); }
std::string last_line(const std::string& s) {
  const std::string t = s.substr(0, s.find_last_not_of('\n') + 1);
  return t.substr(t.find_last_of('\n') == std::string::npos ? 0 : t.find_last_of('\n') + 1);
}
}  // namespace

TEST(EdgeCases, AMillionTriangleMeshLoadsAndGenerates) {
  const std::string dir = test::temp_dir();
#if defined(PINCH_ADDRESS_SANITIZED) || defined(PINCH_THREAD_SANITIZED)
  // under the sanitizers (ten times slower) 172,800 triangles: the same paths, the size is what Release checks
  const core::Mesh m = fine_box({100, 20, 20}, 120);
  ASSERT_GE(m.triangles.size(), 170'000u);
#else
  const core::Mesh m = fine_box({100, 20, 20}, 289);  // 1,002,252 triangles
  ASSERT_GE(m.triangles.size(), 1'000'000u);
#endif
  io::write_stl(dir + "/million.stl", m, "1M-triangle box");
  std::string out;
  ASSERT_EQ(run("info --units mm --json " + dir + "/million.stl", &out), 0) << out;
  const auto j = nlohmann::json::parse(out.substr(out.find('{')));
  EXPECT_EQ(j["triangles"].get<std::size_t>(), m.triangles.size());
  EXPECT_TRUE(j["closed"].get<bool>());
  EXPECT_NEAR(j["volume_mm3"].get<double>(), 100.0 * 20 * 20, 1e-3);
  ASSERT_EQ(run("generate " + dir + "/million.stl --units mm -s " + bar_skeleton(dir + "/s.json", 40) + " -g " + kGripper +
                " --delta-d 20 -o " + dir + "/db.h5 --json", &out), 0) << out;
  const auto g = nlohmann::json::parse(out.substr(out.find('{')));
  EXPECT_GT(g["stable_feasible"].get<int>(), 0);  // a 20 x 20 bar in a 50 mm gripper: stable grasps all along it
}

// A scan-sized file keeps a verb silent for tens of seconds, which looks like a hang: on a terminal (script(1) gives
// one) its steps are named as they start; in a pipe, and for a small part, nothing is added
TEST(EdgeCases, ALargePartsStepsAreNamedOnATerminalOnly) {
  const std::string dir = test::temp_dir();
  const core::Mesh m = fine_box({100, 20, 20}, 135);  // 218,700 triangles, an 11 MB STL
  io::write_stl(dir + "/large.stl", m, "a large box");
  io::write_stl(dir + "/small.stl", fine_box({100, 20, 20}, 2), "a small box");
  const auto on_terminal = [&](const std::string& file, std::string* out) {
    return test::run("script -qec '" + test::pinch_binary() + " info --units mm " + file + "' /dev/null", out);
  };
  std::string out;
  ASSERT_EQ(on_terminal(dir + "/large.stl", &out), 0) << out;
  EXPECT_NE(out.find("pinch: " + dir + "/large.stl: loading 10 MB (import, weld, repair, self-intersections)"),
            std::string::npos) << out;
  ASSERT_EQ(on_terminal(dir + "/small.stl", &out), 0) << out;
  EXPECT_EQ(out.find("loading"), std::string::npos) << out;
  ASSERT_EQ(run("info --units mm " + dir + "/large.stl", &out), 0) << out;
  EXPECT_EQ(out.find("loading"), std::string::npos) << out;
}

TEST(EdgeCases, EachGetsAClearAnswer) {
  const std::string dir = test::temp_dir();
  std::string out;
  // a flat part (a closed box 0.001 mm thick): reported, and generation refuses it in one line or finds only
  // grasps that pinch it across its thickness (z), never crashes
  io::write_stl(dir + "/flat.stl", test::box_mesh({0, 0, 0}, {60, 20, 0.001}), "flat");
  ASSERT_EQ(run("info --units mm " + dir + "/flat.stl", &out), 0) << out;
  const int flat = run("generate " + dir + "/flat.stl --units mm -s " + bar_skeleton(dir + "/flat_s.json", 20) + " -g " + kGripper +
                       " -o " + dir + "/flat.h5 --json", &out);
  if (flat == 0 && nlohmann::json::parse(out.substr(out.find('{')))["robust"].get<int>() > 0) {
    ASSERT_EQ(run("select " + dir + "/flat.h5 --top 100% -o " + dir + "/flat_top.json", &out), 0) << out;
    std::ifstream in(dir + "/flat_top.json");
    const nlohmann::json top = nlohmann::json::parse(in);  // kept: a range-for over parse(in)["grasps"] would dangle
    for (const auto& g : top["grasps"])
      EXPECT_GT(std::abs(g["transform"][8].get<double>()), 0.99) << "p = gripper x, row-major: its z component";
  } else if (flat != 0) {
    EXPECT_LT(flat, 128) << out;
    EXPECT_EQ(last_line(out).rfind("pinch: error: ", 0), 0u) << out;
  }

  // a part wider than the gripper's opening everywhere: refused, naming the gripper's max_opening
  io::write_stl(dir + "/wide.stl", test::box_mesh({0, 0, 0}, {120, 80, 80}), "wide");
  EXPECT_NE(run("generate " + dir + "/wide.stl --units mm -s " + bar_skeleton(dir + "/wide_s.json", 40) + " -g " + kGripper +
                " -o " + dir + "/wide.h5", &out), 0);
  EXPECT_NE(last_line(out).find("max_opening: the gripper closes on the part nowhere"), std::string::npos) << out;
  EXPECT_FALSE(std::filesystem::exists(dir + "/wide.h5"));

  // a square of no thickness stored both ways round (a double-sided export of a sheet): the part's own fault, not
  // the gripper's: refused naming the part file, nothing written
  core::Mesh sheet;
  sheet.vertices = {{-15, -15, 0}, {15, -15, 0}, {15, 15, 0}, {-15, 15, 0}};
  sheet.triangles = {{0, 1, 2}, {0, 2, 3}, {0, 2, 1}, {0, 3, 2}};
  io::write_stl(dir + "/sheet.stl", sheet, "sheet");
  EXPECT_EQ(run("generate " + dir + "/sheet.stl --units mm -s " + bar_skeleton(dir + "/sheet_s.json", 10) + " -g " + kGripper +
                " -o " + dir + "/sheet.h5", &out), 2) << out;
  EXPECT_NE(last_line(out).find("sheet.stl: mesh: an open surface with no thickness"), std::string::npos) << out;
  EXPECT_FALSE(std::filesystem::exists(dir + "/sheet.h5"));

  // a skeleton outside the part: refused, naming the node
  io::write_stl(dir + "/bar.stl", test::box_mesh({0, 0, 0}, {60, 20, 10}), "bar");
  core::Skeleton outside;
  outside.nodes = {{0, 0, 50}, {10, 0, 50}};
  outside.segments = {{0, 1}};
  io::write_skeleton(dir + "/outside.json", outside);
  EXPECT_NE(run("generate " + dir + "/bar.stl --units mm -s " + dir + "/outside.json -g " + kGripper + " -o " + dir + "/o.h5", &out), 0);
  EXPECT_NE(last_line(out).find("outside.json: nodes[0]: outside the part"), std::string::npos) << out;

  // a segment shorter than delta_d: a warning naming it, and the grasps at d = 0 only
  core::Skeleton stub;
  stub.nodes = {{0, 0, 0}, {1, 0, 0}};
  stub.segments = {{0, 1}};
  io::write_skeleton(dir + "/stub.json", stub);
  ASSERT_EQ(run("generate " + dir + "/bar.stl --units mm -s " + dir + "/stub.json -g " + kGripper + " -o " + dir + "/stub.h5", &out), 0) << out;
  EXPECT_NE(out.find("stub.json: segments[0]: shorter than delta_d"), std::string::npos) << out;
}
