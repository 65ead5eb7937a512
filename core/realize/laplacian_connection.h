#pragma once
// Laplacian layer connection (paper 4.2.1): the layers are placed by their transforms (and
// spread, layer_placement.h), the vertices far from the essential cut graph stay exactly
// where their layer puts them, the stitched vertices (over the essential cut graph: corners
// on several layers) sit between their layers, and every other vertex is solved by
// cotangent Laplacian smoothing (base weights, cotan_laplacian.h) with those as Dirichlet
// boundary values, so the layers flow into each other near the cut.
//
// Distance: along the base's edges (Dijkstra, edge_distances.h) from the vertices of the
// essential cut graph, in units of the base's bounding radius; a base vertex farther than
// `threshold` holds all its lifts. The constraint set depends only on the cover and the
// threshold: construct once (the factorisation, stepped if asked), then realize() for every
// placement, a back-substitution with new boundary values.
//
// The essential cut graph is read off the cover itself: a cover vertex has corners on
// several layers exactly when its base vertex lies on an edge with a non-zero layer gap.
// Without an essential cut graph (N = 1, or a cover of N separate copies) every vertex is
// held and the realization is the placement.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/realize/dirichlet_solver.h"
#include "core/realize/layer_placement.h"
#include "core/realize/realization.h"

namespace bcs {

inline constexpr double kDefaultConnectionThreshold = 0.3;  // base bounding radii

enum class ConnectionRole : std::uint8_t {
  smoothed,  // free: solved by Laplacian smoothing
  layer,     // farther than the threshold: held at its layer's placed position
  stitched,  // over the essential cut graph: held at the mean of its corners' layers
};

class LaplacianConnection {
 public:
  // `base`: the cover base the cover was built on. Throws CoverError for a threshold that is
  // negative or not finite, and (in the constructor with Factorise::now, else in prepare())
  // for one that leaves no vertex farther from the essential cut graph (it would hold
  // nothing but the stitches: the message gives the largest distance). With
  // Factorise::in_steps the constructor only checks the threshold, and `cover` and `base`
  // must outlive the prepare() calls.
  LaplacianConnection(const BranchedCover& cover, const SurfaceMesh& base, double threshold_radii,
                      Factorise when = Factorise::now);

  // The next parts of the set-up for about budget_ms (at least one: each vertex's layers,
  // the distances and roles, the cover's Laplacian, its free block, then the factorisation
  // in steps); true once ready.
  bool prepare(double budget_ms);
  double prepare_progress() const;
  std::string prepare_step_name() const;  // "the cover's Laplacian", "factorising (40%)"
  bool ready() const { return solver_ && solver_->ready(); }

  // Positions per cover vertex for this placement (N must be the cover's); held vertices
  // get their placed positions exactly. Throws InternalError before prepare() finished.
  Realization realize(const LayerPlacement& placement) const;

  const std::vector<ConnectionRole>& roles() const { return roles_; }    // per cover vertex
  const std::vector<double>& cut_distance() const { return distance_; }  // per base vertex, absolute
  double threshold() const { return threshold_; }                        // absolute
  int num_smoothed() const { return solver_ ? solver_->num_free() : 0; }

 private:
  enum class Part { layers, roles, laplacian, solver, factorise };
  void set_up(Part part);

  const BranchedCover* cover_;  // until the solver is made
  const SurfaceMesh* base_;
  Part next_ = Part::layers;
  int N_ = 1;
  double threshold_radii_ = 0;
  VertexLayers layers_;
  std::vector<int> base_vertex_;
  std::vector<Vec3> base_positions_;
  std::vector<ConnectionRole> roles_;
  std::vector<char> held_;
  std::vector<double> distance_;
  double threshold_ = 0;
  Eigen::SparseMatrix<double> K_;          // until the solver has its free block
  std::optional<DirichletSolver> solver_;  // made after the roles and K
};

// Construct, factorise and realize in one call.
Realization laplacian_realization(const BranchedCover& cover, const SurfaceMesh& base, const LayerPlacement& placement,
                                  double threshold_radii = kDefaultConnectionThreshold);

}  // namespace bcs
