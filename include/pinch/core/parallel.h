// The one thread launch of the pipeline: generation, scoring and the experiment each hand it their worker.
#pragma once
#include <cstddef>
#include <functional>

namespace pinch::core {

/// Threads to use for `items` work items when `requested` were asked for (0 or less: one per core): at least
/// one, at most one per item.
int worker_threads(int requested, std::size_t items);

/// Runs `worker` once on each of worker_threads(requested, items) threads, this one among them, and returns when
/// every run has. The workers share their items themselves (an atomic counter): which thread does an item never
/// changes a result, because each writes its item's own slot.
void run_workers(int requested, std::size_t items, const std::function<void()>& worker);

}  // namespace pinch::core
