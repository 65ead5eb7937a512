#include "core/field/holonomy.h"

namespace bcs {

int loop_holonomy(const SurfaceMesh& mesh, const EdgeMatching& matching, const DualLoop& loop) {
  long long s = 0;
  for (int h : loop.halfedges) s += matching.crossing_gap(mesh, h);
  return static_cast<int>(s % matching.N);
}

std::vector<int> generator_holonomies(const SurfaceMesh& mesh, const EdgeMatching& matching,
                                      const std::vector<DualLoop>& generators) {
  std::vector<int> out;
  out.reserve(generators.size());
  for (const auto& g : generators) out.push_back(loop_holonomy(mesh, matching, g));
  return out;
}

}  // namespace bcs
