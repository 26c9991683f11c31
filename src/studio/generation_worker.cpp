// The worker thread of the studio's Generate button.
#include "generation_worker.h"

#include <chrono>
#include <cmath>

#include "pinch/grasp/contact_patch.h"
#include "pinch/grasp/generate.h"
#include "pinch/grasp/score.h"

namespace pinch::studio {
namespace {
double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }
}  // namespace

GenerationWorker::~GenerationWorker() {
  cancel();
  wait();
}

void GenerationWorker::wait() {
  if (thread_.joinable()) thread_.join();
}

void GenerationWorker::cancel() { cancel_ = true; }

void GenerationWorker::start(const geom::Part& part, const core::Skeleton& skeleton, const core::GripperSpec& gripper,
                             const core::Params& params) {
  cancel();
  wait();
  cancel_ = false;
  running_ = true;
  done_ = 0;
  total_ = 1;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    preview_ = {};
    preview_.rule = "being generated";
    ++preview_version_;
  }
  started_ = now();
  stage_ = "sampling";
  thread_ = std::thread([this, part, skeleton, gripper, params] {
    try {
      grasp::GenerateOptions o;
      o.cancel = &cancel_;
      o.progress = [this](std::size_t d, std::size_t t) { done_ = d, total_ = 2 * t; };
      o.on_evaluated = [this](const core::GraspSample& g, double q) {
        std::lock_guard<std::mutex> lock(mutex_);
        if (std::isnan(q)) preview_.grasps.push_back({g.index, g.pose, 0.0, 0.0, 0.0});
        else if (q > 0) preview_.grasps.push_back({g.index, g.pose, q, q, q});
        ++preview_version_;
      };
      core::GraspSet set = grasp::generate_grasps(part, skeleton, gripper, params, o);
      samples_ = set.samples.size();
      stage_ = "quality";
      {
        std::lock_guard<std::mutex> lock(mutex_);
        preview_.grasps.clear();  // from here on: the stable ones, as they are scored
        ++preview_version_;
      }
      o.progress = [this](std::size_t d, std::size_t t) { done_ = t + d, total_ = 2 * t; };
      grasp::score_grasps(set, params, o);
      set.scores.columns.emplace_back("lambda_patch", grasp::lambda_patch(part, gripper, params, set));
      std::lock_guard<std::mutex> lock(mutex_);
      result_ = std::move(set);
    } catch (const grasp::Cancelled&) {
      std::lock_guard<std::mutex> lock(mutex_);
      error_ = "generation cancelled";
    } catch (const std::exception& e) {
      std::lock_guard<std::mutex> lock(mutex_);
      error_ = e.what();
    }
    stage_ = "idle";
    running_ = false;
  });
}

double GenerationWorker::progress() const { return total_ ? double(done_) / double(total_) : 0.0; }

double GenerationWorker::samples_per_second() const {
  const double t = now() - started_;
  return t > 0 && samples_ ? double(samples_) / t : 0.0;
}

std::optional<core::GraspSet> GenerationWorker::take_result() {
  std::lock_guard<std::mutex> lock(mutex_);
  std::optional<core::GraspSet> r = std::move(result_);
  result_.reset();
  return r;
}

bool GenerationWorker::take_preview(io::GraspSelection& out, std::size_t& version) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (version == preview_version_) return false;
  out = preview_;
  version = preview_version_;
  return true;
}

std::string GenerationWorker::take_error() {
  std::lock_guard<std::mutex> lock(mutex_);
  std::string e = std::move(error_);
  error_.clear();
  return e;
}

}  // namespace pinch::studio
