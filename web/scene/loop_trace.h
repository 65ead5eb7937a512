#pragma once
// The loop round the inflated ramification point (core/animate/ramification_loop.h) and how
// far a marker has gone round it: lesson 3's "predict, then watch". View state, like the
// fiber: not a scene parameter (not saved, not undone), dropped when the scene's animation no
// longer inflates a ramification point. The loop is computed once per inflation.
#include <memory>
#include <optional>

#include "core/animate/ramification_loop.h"
#include "core/scene/scene.h"

namespace bcs::web {

class LoopTrace {
 public:
  // How far round the loop (0 .. 1), or nullopt: no loop. Throws Error outside 0 .. 1, and
  // when the scene's animation is not a ramification inflation (the loop lives on its chart).
  void set(const Scene& scene, std::optional<double> at);
  // The loop and the marker's place, or nullptr while there is none (none asked for, or the
  // scene's inflation not a ready ramification inflation).
  const RamificationLoop* loop(const Scene& scene) const;
  std::optional<double> at() const { return at_; }

 private:
  std::optional<double> at_;
  mutable std::weak_ptr<const StageInflation> of_;  // the inflation the cached loop was computed on
  mutable std::optional<RamificationLoop> loop_;
};

// The ramification inflation of the scene's realization when it is ready, else nullptr.
const RamificationInflation* ready_ramification_inflation(const Scene& scene);

}  // namespace bcs::web
