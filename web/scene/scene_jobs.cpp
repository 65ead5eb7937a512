#include "web/scene/scene_jobs.h"

#include <algorithm>
#include <chrono>
#include <exception>

#include "core/common/stopwatch.h"
#include "core/mesh/repair/require_closed_manifold.h"
#include "web/platform/error_text.h"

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

void SceneJobs::fail(const std::exception& e, const SceneJob* job) {
  repair_ = {};
  const auto* refused = dynamic_cast<const RepairableMeshError*>(&e);
  if (refused && job && refused->problem.repair) {
    // The page's words: what is wrong, and the repair as a button (not the CLI's option).
    repair_ = {refused->problem.repair_label, *refused->problem.repair, job->target().mesh};
    error_ = refused->problem.what;
  } else {
    error_ = error_text(e);
  }
  if (listener_.error) listener_.error(error_, repair_.label);
}

void SceneJobs::succeeded() {
  error_.clear();
  repair_ = {};
  std::string note = scene_.last_note();
  if (std::exchange(repairing_, false))
    for (const RepairReport& r : scene_.mesh().repairs) note += (note.empty() ? "" : "; ") + r.message;
  if (listener_.done) listener_.done(note);
}

bool SceneJobs::run(const std::function<void(Scene&)>& edit, bool report) {
  cancel();
  const auto t0 = Clock::now();
  try {
    edit(scene_);
    edit_ms_ = ms_since(t0);
    succeeded();
    return true;
  } catch (const std::exception& e) {
    if (report) fail(e, nullptr);
    else error_ = error_text(e);
    return false;
  }
}

bool SceneJobs::start(const std::function<void(Scene&)>& edit, std::function<void()> on_done) {
  cancel();
  try {
    job_ = scene_.make_job(edit);
  } catch (const std::exception& e) {
    fail(e, nullptr);
    last_ = {false, error_, {}};
    return false;
  }
  error_.clear();
  running_ = {};
  on_done_ = std::move(on_done);
  if (!job_) {  // nothing to compute
    last_ = {};
    succeeded();
    if (on_done_) std::exchange(on_done_, nullptr)();
  }
  return true;
}

bool SceneJobs::apply_repair(std::function<void()> on_done) {
  if (repair_.label.empty()) return false;
  MeshSource source = repair_.source;
  repair_enabled(source.repairs, repair_.kind) = true;
  if (!start([&](Scene& s) { s.set_mesh(source); }, std::move(on_done))) return false;
  repairing_ = true;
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
    succeeded();
    if (on_done_) std::exchange(on_done_, nullptr)();
  } catch (const std::exception& e) {
    fail(e, job_.get());
    job_.reset();
    on_done_ = nullptr;
    repairing_ = false;
    last_ = running_;
    last_.ok = false;
    last_.error = error_;
  }
}

}  // namespace bcs::web
