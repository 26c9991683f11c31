// Test paths, a shell runner and analytic fixture meshes.
#include "support/test_paths.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include <unistd.h>

namespace pinch::test {

std::string source_path(const std::string& relative) { return std::string(PINCH_SOURCE_DIR) + "/" + relative; }

std::string shared_path(const std::string& relative) {
  return (std::filesystem::path(PINCH_SOURCE_DIR).parent_path() / "shared" / relative).string();
}

std::string pinch_binary() { return PINCH_BINARY; }
std::string studio_binary() { return PINCH_STUDIO; }

bool has_display() {
  if (std::getenv("DISPLAY")) return true;
  const char* ci = std::getenv("CI");
  if (ci && std::string(ci) == "true") ADD_FAILURE() << "CI must run the tests under a display (scripts/test.sh uses xvfb-run)";
  return false;
}

std::string temp_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = info ? std::string(info->test_suite_name()) + "." + info->name() : "pinch";
  for (char& c : name)
    if (c == '/') c = '_';
  // the process id too: two suites running at once (a sanitizer build beside the plain one) must not share folders
  const auto dir = std::filesystem::temp_directory_path() / ("pinch-test-" + name + "-" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

int run(const std::string& command, std::string* output) {
  FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return -1;
  std::array<char, 4096> buf;
  std::string out;
  std::size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), pipe)) > 0) out.append(buf.data(), n);
  const int status = ::pclose(pipe);
  if (output) *output = out;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

core::Mesh box_mesh(const Eigen::Vector3d& c, const Eigen::Vector3d& size) {
  core::Mesh m;
  const Eigen::Vector3d h = 0.5 * size;
  for (int k = 0; k < 8; ++k)
    m.vertices.emplace_back(c.x() + ((k & 1) ? h.x() : -h.x()), c.y() + ((k & 2) ? h.y() : -h.y()),
                            c.z() + ((k & 4) ? h.z() : -h.z()));
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    m.triangles.emplace_back(q[0], q[1], q[2]);
    m.triangles.emplace_back(q[0], q[2], q[3]);
  }
  return m;
}

core::Mesh cylinder_mesh(double r, double h, int n) {
  core::Mesh m;
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * M_PI * i / n;
    m.vertices.emplace_back(r * std::cos(a), r * std::sin(a), -0.5 * h);
    m.vertices.emplace_back(r * std::cos(a), r * std::sin(a), 0.5 * h);
  }
  const int bottom = static_cast<int>(m.vertices.size());
  m.vertices.emplace_back(0, 0, -0.5 * h);
  m.vertices.emplace_back(0, 0, 0.5 * h);
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    m.triangles.emplace_back(2 * i, 2 * j, 2 * j + 1);
    m.triangles.emplace_back(2 * i, 2 * j + 1, 2 * i + 1);
    m.triangles.emplace_back(bottom, 2 * j, 2 * i);
    m.triangles.emplace_back(bottom + 1, 2 * i + 1, 2 * j + 1);
  }
  return m;
}

}  // namespace pinch::test
