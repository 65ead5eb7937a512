#include "web/scene/construction_view.h"

#include <cmath>

namespace bcs::web {

std::string ConstructionView::step_name(int step) {
  if (step < 0) return "the verified cover";
  if (step == 0) return "seed face";
  if (step <= kGrowthChunks) return "region growing (" + std::to_string(step) + "/" + std::to_string(kGrowthChunks) + ")";
  const int s = step - kGrowthChunks;
  if (s == 1) return "cut graph";
  if (s == 2) return "essential cut graph";
  if (s == 3) return "cut open along the essential cut graph";
  if (s == 4) return "replicate N layers";
  return "stitch across the essential edges (" + std::to_string(s - 4) + "/" + std::to_string(kStitchChunks) + ")";
}

int ConstructionView::faces_reached(int seeds, int faces) const {
  return step == 0 ? seeds : static_cast<int>(std::ceil(double(faces) * step / kGrowthChunks));
}

int ConstructionView::edges_stitched(int edges) const {
  return static_cast<int>(std::ceil(double(edges) * (step - kReplicateStep) / kStitchChunks));
}

const ConstructionSteps& ConstructionView::steps(const Scene& scene) const {
  const std::pair<int, int> now{scene.field_revision(), scene.revision()};
  if (revision_ != now) {
    steps_ = construction_steps(scene.cover_base(), scene.cover().cut);
    revision_ = now;
  }
  return steps_;
}

}  // namespace bcs::web
