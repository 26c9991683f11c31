// Grasp generation and scoring on a worker thread: progress, samples per second, cancel; the UI never waits.
#pragma once
#include <atomic>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "pinch/core/grasp_set.h"
#include "pinch/core/gripper.h"
#include "pinch/core/skeleton.h"
#include "pinch/core/params.h"
#include "pinch/geom/part.h"

namespace pinch::studio {

class GenerationWorker {
 public:
  ~GenerationWorker();
  /// Starts generate + score on copies of the inputs; a running job is cancelled first.
  void start(const geom::Part& part, const core::Skeleton& skeleton, const core::GripperSpec& gripper, const core::Params& params);
  void cancel();
  bool running() const { return running_; }
  double progress() const;          ///< 0 to 1 over both stages
  double samples_per_second() const;
  const char* stage() const { return stage_.load(); }
  /// The finished set (once), or the error of a failed run.
  std::optional<core::GraspSet> take_result();
  std::string take_error();
  void wait();

 private:
  std::thread thread_;
  std::atomic<bool> running_{false}, cancel_{false};
  std::atomic<std::size_t> done_{0}, total_{1}, samples_{0};
  std::atomic<double> started_{0.0};
  std::atomic<const char*> stage_{"idle"};
  std::mutex mutex_;
  std::optional<core::GraspSet> result_;
  std::string error_;
};

}  // namespace pinch::studio
