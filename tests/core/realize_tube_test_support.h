#pragma once
// Shared by the tube realization tests: a preset's tube realization as realize_tubes builds
// it, and the middle of one of its tubes (where the edit tests aim their moves).
#include <cmath>
#include <string>

#include "core/realize/realization_presets.h"
#include "core/realize/tube_realization.h"

namespace bcs_test {

inline bcs::TubeRealization tube_preset(const std::string& name) {
  const bcs::PresetField f = bcs::preset_field(bcs::realization_preset(name));
  bcs::TubeOptions o;
  o.groups = f.groups;
  return bcs::realize_tubes(f.mesh, f.field, f.k, o);
}

// Mean of `positions` over the vertices of tube (i, l) half way along it (chart s near 0.5).
inline bcs::Vec3 tube_middle(const bcs::TubeRealization& r, int i, int l, const std::vector<bcs::Vec3>& positions) {
  const bcs::TubeGeometry& g = r.tubes[i];
  bcs::Vec3 sum = bcs::Vec3::Zero();
  int n = 0;
  for (size_t v = 0; v < g.chart.s.size(); ++v)
    if (std::abs(g.chart.s[v] - 0.5) < 0.05) sum += positions[g.lift[l][v]], ++n;
  return sum / n;
}
inline bcs::Vec3 tube_middle(const bcs::TubeRealization& r, int i, int l) {
  return tube_middle(r, i, l, r.realization.positions);
}

}  // namespace bcs_test
