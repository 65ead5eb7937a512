#include "core/realize/laplacian_connection.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/common/error.h"
#include "core/common/number_text.h"
#include "core/realize/cotan_laplacian.h"
#include "core/realize/edge_distances.h"

namespace bcs {

LaplacianConnection::LaplacianConnection(const BranchedCover& cover, const SurfaceMesh& base, double threshold_radii,
                                         Factorise when)
    : N_(cover.N), layers_(vertex_layers(cover)), base_vertex_(cover.base_vertex), base_positions_(base.positions()) {
  if (!(threshold_radii >= 0) || !std::isfinite(threshold_radii))
    throw CoverError("connection threshold " + short_number(threshold_radii) + " is not a finite number >= 0 (in bounding radii)");
  const int nv = cover.mesh.num_vertices();
  const double radius = bounds_of(base.positions()).radius;
  threshold_ = threshold_radii * radius;
  // The essential cut graph's vertices: base vertices with a stitched lift.
  std::vector<char> on_cut(base.num_vertices(), 0);
  for (int v = 0; v < nv; ++v)
    if (layers_.count(v) > 1) on_cut[base_vertex_[v]] = 1;
  std::vector<int> sources;
  for (int b = 0; b < base.num_vertices(); ++b)
    if (on_cut[b]) sources.push_back(b);
  distance_ = edge_distances(base, halfedge_lengths(base), sources);
  roles_.assign(nv, ConnectionRole::smoothed);
  std::vector<char> held(nv, 0);
  bool any_layer = false;
  for (int v = 0; v < nv; ++v) {
    const double d = distance_[base_vertex_[v]];
    if (layers_.count(v) > 1)
      roles_[v] = ConnectionRole::stitched;
    else if (d > threshold_)
      roles_[v] = ConnectionRole::layer;
    any_layer = any_layer || roles_[v] == ConnectionRole::layer;
    held[v] = roles_[v] != ConnectionRole::smoothed;
  }
  if (!any_layer && nv > 0) {
    const double far = *std::max_element(distance_.begin(), distance_.end());
    throw CoverError("the connection threshold " + short_number(threshold_radii) +
                     " radii holds no vertex at its layer (the farthest vertex from the essential cut graph is " +
                     short_number(far / radius) + " radii away): choose a smaller threshold");
  }
  solver_.emplace(cover_cotan_laplacian(cover, base), held, when);
}

Realization LaplacianConnection::realize(const LayerPlacement& placement) const {
  if (placement.N != N_)
    throw InternalError("LaplacianConnection::realize: a placement of " + std::to_string(placement.N) +
                        " layers for a cover of " + std::to_string(N_));
  Realization r;
  r.mode = RealizationMode::laplacian;
  r.positions = solver_->solve(placed_positions(layers_, base_vertex_, base_positions_, placement));
  return r;
}

Realization laplacian_realization(const BranchedCover& cover, const SurfaceMesh& base, const LayerPlacement& placement,
                                  double threshold_radii) {
  return LaplacianConnection(cover, base, threshold_radii).realize(placement);
}

}  // namespace bcs
