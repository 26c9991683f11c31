// Terminal progress bar, and the steps of a verb on a large part.
#include "progress.h"

#include <unistd.h>

#include <cstdio>

namespace pinch::cli {

Progress::Progress(std::string label, std::string unit, bool enabled)
    : label_(std::move(label)), unit_(std::move(unit)), active_(enabled && ::isatty(1)),
      start_(std::chrono::steady_clock::now()), last_(start_) {}

Progress::~Progress() { finish(); }

void Progress::update(std::size_t done, std::size_t total) {
  if (!active_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  const auto now = std::chrono::steady_clock::now();
  if (done < total && now - last_ < std::chrono::milliseconds(100)) return;
  last_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double rate = elapsed > 0 ? done / elapsed : 0.0;
  const double eta = rate > 0 ? (total - done) / rate : 0.0;
  const int width = 30, filled = total ? static_cast<int>(width * done / total) : width;
  std::string bar(filled, '#');
  bar.resize(width, '.');
  std::printf("\r%s [%s] %3d%% %zu/%zu %.0f %s/s ETA %.0fs ", label_.c_str(), bar.c_str(),
              total ? static_cast<int>(100 * done / total) : 100, done, total, rate, unit_.c_str(), eta);
  std::fflush(stdout);
  drawn_ = true;
}

void Progress::finish() {
  if (!active_ || !drawn_) return;
  std::printf("\r%*s\r", 100, "");
  std::fflush(stdout);
  drawn_ = false;
}

void announce_step(const std::string& part_file, const std::string& step) {
  if (!::isatty(2)) return;
  std::fprintf(stderr, "pinch: %s: %s\n", part_file.c_str(), step.c_str());
}

}  // namespace pinch::cli
