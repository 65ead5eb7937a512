#include "core/realize/laplacian_connection.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>

#include "core/common/error.h"
#include "core/common/parts_within_budget.h"
#include "core/common/stopwatch.h"
#include "core/common/number_text.h"
#include "core/realize/cotan_laplacian.h"
#include "core/realize/edge_distances.h"

namespace bcs {

LaplacianConnection::LaplacianConnection(const BranchedCover& cover, const SurfaceMesh& base, double threshold_radii,
                                         Factorise when)
    : cover_(&cover), base_(&base), N_(cover.N), threshold_radii_(threshold_radii) {
  if (!(threshold_radii >= 0) || !std::isfinite(threshold_radii))
    throw CoverError("connection threshold " + short_number(threshold_radii) + " is not a finite number >= 0 (in bounding radii)");
  if (when == Factorise::now) prepare(std::numeric_limits<double>::infinity());
}

void LaplacianConnection::set_up(Part part) {
  const BranchedCover& cover = *cover_;
  const SurfaceMesh& base = *base_;
  const int nv = cover.mesh.num_vertices();
  switch (part) {
    case Part::layers:
      layers_ = vertex_layers(cover);
      base_vertex_ = cover.base_vertex;
      base_positions_ = base.positions();
      break;
    case Part::roles: {
      const double radius = bounds_of(base.positions()).radius;
      threshold_ = threshold_radii_ * radius;
      // The essential cut graph's vertices: base vertices with a stitched lift.
      std::vector<char> on_cut(base.num_vertices(), 0);
      for (int v = 0; v < nv; ++v)
        if (layers_.count(v) > 1) on_cut[base_vertex_[v]] = 1;
      std::vector<int> sources;
      for (int b = 0; b < base.num_vertices(); ++b)
        if (on_cut[b]) sources.push_back(b);
      distance_ = edge_distances(base, halfedge_lengths(base), sources);
      roles_.assign(nv, ConnectionRole::smoothed);
      held_.assign(nv, 0);
      bool any_layer = false;
      for (int v = 0; v < nv; ++v) {
        const double d = distance_[base_vertex_[v]];
        if (layers_.count(v) > 1)
          roles_[v] = ConnectionRole::stitched;
        else if (d > threshold_)
          roles_[v] = ConnectionRole::layer;
        any_layer = any_layer || roles_[v] == ConnectionRole::layer;
        held_[v] = roles_[v] != ConnectionRole::smoothed;
      }
      if (!any_layer && nv > 0) {
        const double far = *std::max_element(distance_.begin(), distance_.end());
        throw CoverError("the connection threshold " + short_number(threshold_radii_) +
                         " radii holds no vertex at its layer (the farthest vertex from the essential cut graph is " +
                         short_number(far / radius) + " radii away): choose a smaller threshold");
      }
      break;
    }
    case Part::laplacian: K_ = cover_cotan_laplacian(cover, base); break;
    case Part::solver:
      solver_.emplace(K_, held_, Factorise::in_steps);
      K_ = {};
      held_ = {};
      cover_ = nullptr, base_ = nullptr;
      break;
    case Part::factorise: break;
  }
}

bool LaplacianConnection::prepare(double budget_ms) {
  // Instructions per part at 160k cover triangles (millions): 39, 28, 77, 42.
  static constexpr double kCost[] = {39, 28, 77, 42};
  const auto start = std::chrono::steady_clock::now();
  if (next_ != Part::factorise) {
    next_ = static_cast<Part>(run_parts_within(static_cast<int>(next_), kCost, budget_ms, [&](int p) { set_up(static_cast<Part>(p)); }));
    if (next_ != Part::factorise || ms_since(start) >= budget_ms) return false;
  }
  return solver_->prepare(budget_ms - ms_since(start));
}

double LaplacianConnection::prepare_progress() const {
  // The four parts before the factorisation as a tenth each (about their share at 160k
  // cover triangles), the factorisation the rest.
  if (next_ != Part::factorise) return 0.1 * static_cast<int>(next_);
  return 0.4 + 0.6 * solver_->prepare_progress();
}

std::string LaplacianConnection::prepare_step_name() const {
  switch (next_) {
    case Part::layers: return "each vertex's layers";
    case Part::roles: return "distances to the essential cut graph";
    case Part::laplacian: return "the cover's Laplacian";
    case Part::solver: return "the free vertices' block";
    case Part::factorise: break;
  }
  return "factorising (" + std::to_string(static_cast<int>(100 * solver_->prepare_progress())) + "%)";
}

Realization LaplacianConnection::realize(const LayerPlacement& placement) const {
  if (placement.N != N_)
    throw InternalError("LaplacianConnection::realize: a placement of " + std::to_string(placement.N) +
                        " layers for a cover of " + std::to_string(N_));
  if (!ready()) throw InternalError("LaplacianConnection::realize before prepare() finished: this is a bug");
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
