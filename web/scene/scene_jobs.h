#pragma once
// Runs the edits of one Scene for the app: at once (run), or as a SceneJob in steps over the
// next frames (start, then advance() once per frame), with the figures state() reports. A
// thrown core error is reported (one line, through the Reporter) and the scene kept as it was.
// No GL.
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/scene/scene.h"

namespace bcs::web {

// What a staged edit spent: each step's step name and milliseconds.
struct JobFigures {
  bool ok = true;
  std::string error;
  std::vector<std::pair<std::string, double>> step_ms;
  double total_ms() const;
  double longest_step_ms() const;
};

class SceneJobs {
 public:
  using Reporter = std::function<void(const std::string&)>;
  SceneJobs(Scene& scene, Reporter report) : scene_(scene), report_(std::move(report)) {}

  // Runs `edit` now (dropping a job in flight). Returns whether it succeeded; a failure is
  // reported when `report` (the bridge reports its own) and kept in last_error().
  bool run(const std::function<void(Scene&)>& edit, bool report = true);
  // Stages `edit` (bad arguments fail at once: reported, false); advance() then runs steps
  // for up to kFrameBudgetMs a frame (at least one), commits when done and calls `on_done`.
  bool start(const std::function<void(Scene&)>& edit, std::function<void()> on_done = {});
  void advance();
  void cancel() { job_.reset(), on_done_ = nullptr; }

  static constexpr double kFrameBudgetMs = 8;  // one step is never split
  bool busy() const { return job_ != nullptr; }
  const SceneJob* job() const { return job_.get(); }
  const JobFigures& running() const { return running_; }  // of the job in flight
  const JobFigures& last() const { return last_; }        // of the last job that ended
  const std::string& last_error() const { return error_; }
  double last_edit_ms() const { return edit_ms_; }

 private:
  void fail(const std::string& message);

  Scene& scene_;
  Reporter report_;
  std::unique_ptr<SceneJob> job_;
  std::function<void()> on_done_;
  JobFigures running_, last_;
  std::string error_;
  double edit_ms_ = 0;
};

}  // namespace bcs::web
