#pragma once
// A disk patch (region_patch.h) mapped onto the unit disk: the boundary loop on the unit
// circle by arc length, counter-clockwise seen from the normals (the patch on its left), its
// first vertex at angle 0; the interior harmonic with positive cotangent weights
// (chart_weights.h), which makes the map one-to-one (Tutte's embedding). A Moebius map of the
// disk, z -> (z - a) / (1 - conj(a) z), then moves the chosen centre vertex from its harmonic
// image a to 0: a conformal bijection of the disk onto itself that fixes the circle as a set,
// close to the identity because a lies near 0 for a disk grown round its centre.
// Factorised once (stepped if asked); the chart is computed when the factorisation is done.
#include <optional>
#include <vector>

#include <Eigen/Dense>

#include "core/animate/stepped_chart.h"
#include "core/mesh/surface_mesh.h"
#include "core/realize/dirichlet_solver.h"

namespace bcs {

class DiskParametrisation : public SteppedChart {
 public:
  // `disk`: a patch that is a disk (region_shape_problem(disk, 1, 1) == ""); `centre`: one
  // of its interior vertices. Throws CoverError when `centre` lies on the boundary (the disk
  // does not surround it) and MeshError for a degenerate face.
  DiskParametrisation(const SurfaceMesh& disk, int centre, Factorise when = Factorise::now);

  bool prepare(double budget_ms) override;
  double prepare_progress() const override { return solver_->prepare_progress(); }
  bool ready() const override { return !uv_.empty(); }

  // Per patch vertex: its point of the closed unit disk; the centre at exactly 0, the boundary
  // on the circle. InternalError before prepare() finished.
  const std::vector<Eigen::Vector2d>& uv() const;
  const std::vector<int>& boundary() const { return boundary_; }  // patch vertices, in order

 private:
  void finish();

  int centre_ = -1;
  std::vector<int> boundary_;
  Eigen::MatrixXd values_;  // n x 2: the circle on the boundary
  std::optional<DirichletSolver> solver_;
  std::vector<Eigen::Vector2d> uv_;
};

}  // namespace bcs
