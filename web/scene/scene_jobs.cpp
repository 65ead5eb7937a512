#include "web/scene/scene_jobs.h"

#include <algorithm>
#include <chrono>
#include <exception>

#include "core/common/stopwatch.h"

namespace bcs::web {

namespace {
using Clock = std::chrono::steady_clock;
}  // namespace

double JobFigures::total_ms() const {
  double t = 0;
  for (const auto& s : step_ms) t += s.second;
  return t;
}

double JobFigures::longest_step_ms() const {
  double t = 0;
  for (const auto& s : step_ms) t = std::max(t, s.second);
  return t;
}

void SceneJobs::fail(const std::string& message) {
  error_ = message;
  if (report_) report_(error_);
}

bool SceneJobs::run(const std::function<void(Scene&)>& edit, bool report) {
  cancel();
  const auto t0 = Clock::now();
  try {
    edit(scene_);
    error_.clear();
    edit_ms_ = ms_since(t0);
    return true;
  } catch (const std::exception& e) {
    error_ = e.what();
    if (report && report_) report_(error_);
    return false;
  }
}

bool SceneJobs::start(const std::function<void(Scene&)>& edit, std::function<void()> on_done) {
  cancel();
  try {
    job_ = scene_.make_job(edit);
  } catch (const std::exception& e) {
    last_ = {false, e.what(), {}};
    fail(e.what());
    return false;
  }
  error_.clear();
  running_ = {};
  on_done_ = std::move(on_done);
  if (!job_) {  // nothing to compute
    last_ = {};
    if (on_done_) std::exchange(on_done_, nullptr)();
  }
  return true;
}

void SceneJobs::advance() {
  if (!job_) return;
  const auto t0 = Clock::now();
  try {
    do {
      const auto ts = Clock::now();
      std::string name = job_->step_name();
      job_->step();
      running_.step_ms.emplace_back(std::move(name), ms_since(ts));
    } while (!job_->done() && ms_since(t0) < kFrameBudgetMs);
    if (!job_->done()) return;
    scene_.finish(*job_);
    job_.reset();
    edit_ms_ = running_.total_ms();
    last_ = running_;
    if (on_done_) std::exchange(on_done_, nullptr)();
  } catch (const std::exception& e) {
    job_.reset();
    on_done_ = nullptr;
    last_ = running_;
    last_.ok = false;
    last_.error = e.what();
    fail(e.what());
  }
}

}  // namespace bcs::web
