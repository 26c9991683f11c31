// A progress bar with rate and ETA, drawn only when stdout is a terminal; the steps of a verb on a large part.
#pragma once
#include <chrono>
#include <cstddef>
#include <mutex>
#include <string>

namespace pinch::cli {

class Progress {
 public:
  /// Draws only if `enabled` and stdout is a TTY.
  Progress(std::string label, std::string unit, bool enabled);
  ~Progress();
  /// Thread-safe; redraws at most ten times a second.
  void update(std::size_t done, std::size_t total);
  void finish();

 private:
  std::string label_, unit_;
  bool active_;
  bool drawn_ = false;
  std::mutex mutex_;
  std::chrono::steady_clock::time_point start_, last_;
};

/// A part file this large (bytes), or a mesh of this many triangles, is a scan whose steps take seconds each.
inline constexpr std::size_t kLargePartBytes = 10u << 20;
inline constexpr std::size_t kLargePartTriangles = 200000;
/// Names a step of a verb on a large part as it starts ("pinch: ring.stl: loading 150 MB"), on stderr and only when
/// stderr is a terminal: such a part keeps a verb silent for tens of seconds otherwise, which looks like a hang.
void announce_step(const std::string& part_file, const std::string& step);

}  // namespace pinch::cli
