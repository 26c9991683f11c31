// A progress bar with rate and ETA, drawn only when stdout is a terminal.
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

}  // namespace pinch::cli
