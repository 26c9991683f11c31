// A background job of the studio (generation, a pile, a pick, sensing, a suggested skeleton): run on its own thread,
// polled once a frame, with a progress share, a stage, a cancel and, for generation, a stream of partial results.
#pragma once
#include <atomic>
#include <chrono>
#include <functional>
#include <future>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

namespace pinch::studio {

/// What the work sees: where it has got to (0..1, and a word for the stage) and whether it was asked to stop.
struct JobControl {
  std::atomic<double> progress{0.0};
  std::atomic<const char*> stage{""};
  std::atomic<bool> cancelled{false};
  std::atomic<double> rate{0.0};  ///< items a second, when the work counts any (generation: samples)
};

/// A value the work updates while it runs and the UI reads once a frame: each update bumps a version, so a reader
/// copies it only when it changed.
template <class P>
class Stream {
 public:
  template <class Change>
  void update(Change&& change) {
    std::lock_guard<std::mutex> lock(mutex_);
    change(value_);
    ++version_;
  }
  /// Copies the value into `out` unless `version` is already the current one; returns whether it copied.
  bool take(P& out, std::size_t& version) const {
    std::lock_guard<std::mutex> lock(mutex_);
    if (version == version_) return false;
    out = value_;
    version = version_;
    return true;
  }

 private:
  mutable std::mutex mutex_;
  P value_{};
  std::size_t version_ = 1;
};

template <class T>
class Job {
 public:
  using Work = std::function<T(JobControl&)>;
  Job() = default;
  Job(const Job&) = delete;
  Job& operator=(const Job&) = delete;
  /// A job still running is asked to stop; the future's destructor then waits for it.
  ~Job() { cancel(); }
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
  double rate() const { return control_ ? control_->rate.load() : 0.0; }
  /// The result once the work is done (its exception is rethrown here); nothing while it runs or once cancelled,
  /// whether the work stopped by returning or by throwing.
  std::optional<T> take() {
    if (!ready()) return std::nullopt;
    if (cancel_requested()) {
      try {
        (void)future_.get();
      } catch (...) {
      }
      return std::nullopt;
    }
    return future_.get();
  }

 private:
  std::future<T> future_;
  std::shared_ptr<JobControl> control_;
};

}  // namespace pinch::studio
