// Where tests find the repository, the pinch binary and ../shared/, plus small shared fixtures.
#pragma once
#include <string>

#include "pinch/core/mesh.h"

namespace pinch::test {

std::string source_path(const std::string& relative);  ///< a path inside the repository
std::string shared_path(const std::string& relative);  ///< a path inside ../shared/ (next to the repository)
std::string pinch_binary();
std::string studio_binary();
/// True when a display is set. Without one it records a failure under CI=true (CI must run the window tests, under
/// xvfb-run: scripts/test.sh) and returns false, so the caller skips.
bool has_display();
std::string temp_dir();                                ///< a fresh folder for this test
/// Runs a shell command, returns its exit code; stdout and stderr go to `output` together.
int run(const std::string& command, std::string* output = nullptr);

/// An axis-aligned closed box mesh, outward wound, centred at `centre` with the given full size.
core::Mesh box_mesh(const Eigen::Vector3d& centre, const Eigen::Vector3d& size);
/// A closed cylinder along z of radius r and height h centred at the origin, with n sides.
core::Mesh cylinder_mesh(double r, double h, int n);

}  // namespace pinch::test
