#pragma once
// Dragging a singularity glyph: the singularity follows the pointer live (one move, re-solve,
// rebuild and upload per frame) as long as one such move takes under kLiveDragMs, else the
// target is previewed and the move made on release. The whole drag is one undo step (a scene
// gesture); a cancelled drag puts the singularity back. No GL.
#include <functional>

#include "web/scene/scene_jobs.h"

namespace bcs::web {

class SingularityDrag {
 public:
  static constexpr double kLiveDragMs = 80;

  void begin(Scene& scene, int vertex);
  bool active() const { return from_ >= 0; }
  int source() const { return from_; }  // where the drag began
  int at() const { return at_; }        // where the singularity is now
  int target() const { return to_; }    // the vertex under the pointer
  void aim(int vertex) { to_ = vertex; }
  // The target is shown as a preview: the move waits for the release.
  bool previewing() const { return active() && to_ >= 0 && to_ != at_; }
  // Once per frame: moves the singularity to the target while the drag is live; `upload`
  // (the GPU sync) is timed with the move. Returns whether the scene changed.
  bool update(SceneJobs& jobs, const std::function<void()>& upload);
  // Makes the last move, closes the gesture; returns whether the scene changed over the drag.
  bool end(Scene& scene, SceneJobs& jobs);

 private:
  int from_ = -1, to_ = -1, at_ = -1;
  bool live_ = true;
  int revision_ = 0;  // the scene's revision when the drag began
};

}  // namespace bcs::web
