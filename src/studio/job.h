// A background job of the studio (a pile, a suggested skeleton, and later picks): run on its own thread, polled once
// a frame, with a progress share and a cancel. Generation streams its glyphs and has its own GenerationWorker.
#pragma once
#include <atomic>
#include <chrono>
#include <functional>
#include <future>
#include <memory>
#include <optional>
#include <string>

namespace pinch::studio {

/// What the work sees: where it has got to (0..1, and a word for the stage) and whether it was asked to stop.
struct JobControl {
  std::atomic<double> progress{0.0};
  std::atomic<const char*> stage{""};
  std::atomic<bool> cancelled{false};
};

template <class T>
class Job {
 public:
  using Work = std::function<T(JobControl&)>;
  /// Starts `work`, unless a job is running (one at a time); returns whether it started.
  bool start(Work work) {
    if (running()) return false;
    control_ = std::make_shared<JobControl>();
    future_ = std::async(std::launch::async, [w = std::move(work), c = control_] { return w(*c); });
    return true;
  }
  /// From start until its result is taken.
  bool running() const { return future_.valid(); }
  bool ready() const { return future_.valid() && future_.wait_for(std::chrono::seconds(0)) == std::future_status::ready; }
  void wait() const {
    if (future_.valid()) future_.wait();
  }
  /// Asks the work to stop. Work with no place to stop runs on, and its result is dropped.
  void cancel() {
    if (control_) control_->cancelled = true;
  }
  bool cancel_requested() const { return control_ && control_->cancelled; }
  double progress() const { return control_ ? control_->progress.load() : 0.0; }
  const char* stage() const { return control_ ? control_->stage.load() : ""; }
  /// The result once the work is done (its exception is rethrown here); nothing while it runs or once cancelled.
  std::optional<T> take() {
    if (!ready()) return std::nullopt;
    const bool cancelled = cancel_requested();
    T result = future_.get();
    if (cancelled) return std::nullopt;
    return result;
  }

 private:
  std::future<T> future_;
  std::shared_ptr<JobControl> control_;
};

}  // namespace pinch::studio
