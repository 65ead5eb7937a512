#include "web/scene/singularity_drag.h"

#include <chrono>

#include "core/common/stopwatch.h"

namespace bcs::web {

void SingularityDrag::begin(Scene& scene, int vertex) {
  from_ = to_ = at_ = vertex;
  live_ = true;
  revision_ = scene.revision();
  scene.begin_gesture();
}

bool SingularityDrag::update(SceneJobs& jobs, const std::function<void()>& upload) {
  if (!active() || !live_ || to_ < 0 || to_ == at_) return false;
  const int from = at_, to = to_;
  const auto t0 = std::chrono::steady_clock::now();
  // A refused target (another singularity there) leaves it where it is, silently: the
  // pointer moves on. Only the release reports.
  if (!jobs.run([&](Scene& s) { s.move_singularity(from, to); }, false)) return false;
  at_ = to;
  upload();
  if (ms_since(t0) > kLiveDragMs) live_ = false;
  return true;
}

bool SingularityDrag::end(Scene& scene, SceneJobs& jobs) {
  const int from = from_, at = at_, to = to_;
  from_ = to_ = at_ = -1;
  if (from < 0) return false;
  if (to >= 0 && to != at) jobs.run([&](Scene& s) { s.move_singularity(at, to); });
  scene.end_gesture();
  return scene.revision() != revision_;
}

}  // namespace bcs::web
