#pragma once
// The construction step the Scene panel shows (core/cover/construction_steps.h as a sequence
// a student steps through): the seed face, region growing in kGrowthChunks chunks, the cut
// graph, the essential cut graph, the base cut open, the N layers replicated, then stitching
// in kStitchChunks chunks. Step -1 is the finished, verified cover. No GL.
#include <string>
#include <utility>

#include "core/cover/construction_steps.h"
#include "core/scene/scene.h"

namespace bcs::web {

class ConstructionView {
 public:
  static constexpr int kGrowthChunks = 12;
  static constexpr int kStitchChunks = 6;
  static constexpr int kCutGraphStep = kGrowthChunks + 1;  // then essential, cut open, replicate
  static constexpr int kReplicateStep = kGrowthChunks + 4;

  int step = -1;  // the step shown, -1: the finished cover

  static int num_steps() { return 1 + kGrowthChunks + 4 + kStitchChunks; }
  static std::string step_name(int step);
  std::string step_name() const { return step_name(step); }
  // The layers exist from the replicate step on (and in the finished cover).
  bool cover_built() const { return step < 0 || step >= kReplicateStep; }
  // During region growing (steps 0..kGrowthChunks): how many of `faces` faces are reached.
  int faces_reached(int seeds, int faces) const;
  // From the replicate step on: how many of `edges` essential edges are stitched.
  int edges_stitched(int edges) const;

  // The construction of the scene's cover, computed when first asked after an edit.
  const ConstructionSteps& steps(const Scene& scene) const;

 private:
  mutable std::pair<int, int> revision_{-1, -1};  // (field revision, revision) steps_ is of
  mutable ConstructionSteps steps_;
};

}  // namespace bcs::web
