// Worker threads for the pipeline's parallel loops.
#include "pinch/core/parallel.h"

#include <algorithm>
#include <thread>
#include <vector>

namespace pinch::core {

int worker_threads(int requested, std::size_t items) {
  const int wanted = requested > 0 ? requested : static_cast<int>(std::thread::hardware_concurrency());
  return std::max(1, static_cast<int>(std::min<std::size_t>(std::max(wanted, 1), std::max<std::size_t>(items, 1))));
}

void run_workers(int requested, std::size_t items, const std::function<void()>& worker) {
  std::vector<std::thread> pool;
  for (int k = 1; k < worker_threads(requested, items); ++k) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
}

}  // namespace pinch::core
