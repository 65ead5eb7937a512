#include "core/animate/chart_weights.h"

#include <algorithm>

#include "core/realize/cotan_laplacian.h"

namespace bcs {

std::vector<double> positive_cotangents(const SurfaceMesh& patch) {
  std::vector<double> cot = halfedge_cotangents(patch);
  for (int h = 0; h < patch.num_halfedges(); ++h) {
    const int t = patch.twin(h);
    if (t < 0) {
      cot[h] = std::max(cot[h], kMinChartEdgeWeight);
    } else if (h < t && cot[h] + cot[t] < kMinChartEdgeWeight) {
      const double raise = 0.5 * (kMinChartEdgeWeight - cot[h] - cot[t]);
      cot[h] += raise;
      cot[t] += raise;
    }
  }
  return cot;
}

}  // namespace bcs
