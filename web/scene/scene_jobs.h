#pragma once
// Runs the edits of one Scene for the app: at once (run), or as a SceneJob in steps over the
// next frames (start, then advance() once per frame), with the figures state() reports. A
// thrown core error is reported (one line, through the Listener) and the scene kept as it was;
// a mesh refused with a repair that fixes it (RepairableMeshError) is reported in the page's
// words with that repair, which apply_repair() then runs. Every edit that succeeds is told to
// the Listener with what it did unasked (Scene::last_note, or what a repair did). No GL.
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
  struct Listener {
    std::function<void(const std::string& message, const std::string& repair_label)> error;
    std::function<void(const std::string& note)> done;  // note "" when there is nothing to say
  };
  SceneJobs(Scene& scene, Listener listener) : scene_(scene), listener_(std::move(listener)) {}

  // Runs `edit` now (dropping a job in flight). Returns whether it succeeded; a failure is
  // reported when `report` (the bridge reports its own) and kept in last_error().
  bool run(const std::function<void(Scene&)>& edit, bool report = true);
  // Stages `edit` (bad arguments fail at once: reported, false); advance() then runs steps
  // for up to kFrameBudgetMs a frame (at least one), commits when done and calls `on_done`.
  bool start(const std::function<void(Scene&)>& edit, std::function<void()> on_done = {});
  void advance();
  void cancel() { job_.reset(), on_done_ = nullptr, repairing_ = false; }

  static constexpr double kFrameBudgetMs = 8;  // one step is never split
  bool busy() const { return job_ != nullptr; }
  const SceneJob* job() const { return job_.get(); }
  const JobFigures& running() const { return running_; }  // of the job in flight
  const JobFigures& last() const { return last_; }        // of the last job that ended
  const std::string& last_error() const { return error_; }
  double last_edit_ms() const { return edit_ms_; }

  // The repair the last refused mesh offers (its button label), and running it: the same
  // mesh source with that repair on, staged like a load. False when there is none.
  const std::string& repair_label() const { return repair_.label; }
  bool apply_repair(std::function<void()> on_done = {});

 private:
  void fail(const std::exception& e, const SceneJob* job);
  void succeeded();

  struct PendingRepair {
    std::string label;
    RepairKind kind = RepairKind::fill_holes;
    MeshSource source;
  };
  Scene& scene_;
  Listener listener_;
  PendingRepair repair_;
  bool repairing_ = false;  // the job in flight is apply_repair's
  std::unique_ptr<SceneJob> job_;
  std::function<void()> on_done_;
  JobFigures running_, last_;
  std::string error_;
  double edit_ms_ = 0;
};

}  // namespace bcs::web
