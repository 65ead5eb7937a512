#include "web/scene/loop_trace.h"

#include "core/common/error.h"

namespace bcs::web {

const RamificationInflation* ready_ramification_inflation(const Scene& scene) {
  const RealizationStage& r = scene.realization();
  if (r.animation.kind != InflationKind::ramification || !r.inflation || !r.inflation->inflation) return nullptr;
  const auto* inf = dynamic_cast<const RamificationInflation*>(r.inflation->inflation.get());
  return inf && inf->ready() ? inf : nullptr;
}

void LoopTrace::set(const Scene& scene, std::optional<double> at) {
  if (at && !(*at >= 0 && *at <= 1)) throw Error("the loop's trace runs from 0 (start) to 1 (closed)");
  if (at && scene.realization().animation.kind != InflationKind::ramification)
    throw Error("a loop is traced round an inflated ramification point: set the animation to one first");
  at_ = at;
}

const RamificationLoop* LoopTrace::loop(const Scene& scene) const {
  if (!at_) return nullptr;
  const RamificationInflation* inf = ready_ramification_inflation(scene);
  if (!inf) return nullptr;
  const std::shared_ptr<const StageInflation> of = scene.realization().inflation;
  if (!loop_ || of_.lock() != of || loop_->vertex != inf->vertex()) {
    const VerifiedCover& vc = *scene.realization().cover;
    loop_ = ramification_loop(vc.cover, vc.safe.mesh, *inf);
    of_ = of;
  }
  return &*loop_;
}

}  // namespace bcs::web
