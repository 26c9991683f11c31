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
#include "pinch/io/grasp_selection_file.h"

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
  /// The glyphs evaluated so far, so they appear while the job runs: while sampling, every sample that found
  /// contacts (q = r = Q = 0, drawn smallest); while scoring, every stable one with q (as r and Q too).
  /// Returns false, and leaves `out` alone, when nothing changed since `version`, which it then updates.
  bool take_preview(io::GraspSelection& out, std::size_t& version);

 private:
  std::thread thread_;
  std::atomic<bool> running_{false}, cancel_{false};
  std::atomic<std::size_t> done_{0}, total_{1}, samples_{0};
  std::atomic<double> started_{0.0};
  std::atomic<const char*> stage_{"idle"};
  std::mutex mutex_;
  std::optional<core::GraspSet> result_;
  io::GraspSelection preview_;
  std::size_t preview_version_ = 0;
  std::string error_;
};

}  // namespace pinch::studio
