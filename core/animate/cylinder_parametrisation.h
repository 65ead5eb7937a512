#pragma once
// An annulus patch (region_patch.h) unfolded onto the rectangle [0, 1] x [0, 1] as in the
// paper's section 7: a shortest edge path P (the cut) joins the two boundary loops; the left
// and right sides are the loops, the bottom and top sides the two sides of the cut.
//  - x is the harmonic function with x = 0 on loop A and x = 1 on loop B, solved on the
//    whole annulus (the cut plays no part in it), so each vertex of P has one x, the same on
//    the top and the bottom, and x has no seam. Should x not increase along P (P is nearly a
//    gradient line of x, so it does), x is solved like y instead, by arc length along P.
//  - y runs once round: on the loops by arc length from the cut's ends, 0 on the bottom side
//    of the cut and 1 on its top side, harmonic inside.
// Both are harmonic with the same positive cotangent weights (chart_weights.h), so (x, y) is
// Tutte's embedding of the cut-open disk with its boundary on the rectangle's outline, in
// order: one-to-one (Tutte 1963, Floater 2003).
//
// The patch is not cut: every vertex keeps one (x, y), a vertex of P its bottom value y = 0,
// and a face on the right of P (walking from A to B) sees y + 1 at its corners on P
// (corner_shift). The jump enters y's system as a right-hand side, so no vertex is doubled.
// y increases to the left of x: (x, y) has the surface's orientation, and a map that is
// periodic in y (the half torus) sees one continuous chart. Two factorisations (x's and
// y's), stepped if asked; the chart is computed when both are done.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "core/mesh/surface_mesh.h"
#include "core/realize/dirichlet_solver.h"

namespace bcs {

class CylinderParametrisation {
 public:
  // `annulus`: a patch with region_shape_problem(annulus, 0, 2) == "". Loop A is the boundary
  // loop with the smallest halfedge id. Throws CoverError for a boundary_face_problem
  // (region_patch.h: such a face would be flat on one straight side) or
  // when the cut meets itself across a face (the band is too thin there), MeshError for a
  // degenerate face.
  CylinderParametrisation(const SurfaceMesh& annulus, Factorise when = Factorise::now);

  bool prepare(double budget_ms);
  double prepare_progress() const { return 0.5 * (x_solver_->prepare_progress() + y_solver_->prepare_progress()); }
  bool ready() const { return !xy_.empty(); }

  // Per patch vertex: (x, y) in [0, 1] x [0, 1). InternalError before prepare() finished.
  const std::vector<Eigen::Vector2d>& xy() const;
  // Per patch face and corner: 1 where the corner's y is read as y + 1 (on the cut, right of it).
  const std::vector<std::array<char, 3>>& corner_shift() const { return shift_; }
  const std::vector<int>& cut() const { return cut_; }        // patch vertices of P, from A to B
  const std::vector<int>& loop_a() const { return loop_a_; }  // patch vertices, in increasing y from the cut
  const std::vector<int>& loop_b() const { return loop_b_; }
  // Whether x is the annulus's own harmonic function (it increased along P), not the fallback.
  bool harmonic_x() const { return harmonic_x_; }

 private:
  void find_cut(const SurfaceMesh& annulus, const std::vector<double>& length);
  void shift_right_of_cut(const SurfaceMesh& annulus);
  void set_boundary_values(const SurfaceMesh& annulus, const std::vector<std::vector<int>>& loops,
                           const std::vector<double>& length);
  void set_jump(const SurfaceMesh& annulus, const std::vector<double>& cot);

  std::vector<int> cut_, loop_a_, loop_b_;
  std::vector<std::array<char, 3>> shift_;
  std::vector<char> on_loops_, on_loops_or_cut_;  // held by x's system, by y's
  Eigen::MatrixXd x_values_, y_values_, y_rhs_;   // n x 1
  std::optional<DirichletSolver> x_solver_, y_solver_;
  std::vector<Eigen::Vector2d> xy_;
  bool harmonic_x_ = true;
};

}  // namespace bcs
