#pragma once
// An annulus patch (region_patch.h) unfolded onto the flat cylinder [0, 1] x (R mod 1), the
// paper's rectangle with its top and bottom glued, as in section 7: a shortest edge path P
// (the cut) joins the two boundary loops; the left and right sides are the loops, the
// bottom and top the two sides of the cut, each vertex of P with one x on both.
//  - x: harmonic, 0 on loop A and 1 on loop B.
//  - y: once round: harmonic, 1 more on the top side of the cut than on its bottom side (a
//    harmonic function with period 1 round the annulus), free on both loops (the natural
//    boundary condition) and 0 at the cut's start on loop A. This is the discrete conjugate
//    of x up to scale: the unfolding is as near conformal as the mesh allows, and it follows
//    the band, not its boundaries. (Holding y by arc length on the loops, as an earlier
//    version did, sheared the band wherever a boundary ran much longer or shorter than the
//    loop beside it, as near a ramification point, whose cone angle is 2 pi e: faces of a
//    sixth of the band's width then spanned up to a tenth of the period and turned over on
//    the half torus. docs/realization.md has the figures.) No vertex of the cut is held, so the unfolding has no
//    seam: the cut only says where the period is.
// Both use the same positive cotangent weights (chart_weights.h), with their own held
// vertices (two factorisations of the band's small system). x is a Tutte-like harmonic
// function between the two loops; the tests check that the chart does not fold.
//
// The patch is not cut: every vertex keeps one (x, y), and a face on the right of P (walking
// from A to B) sees y + 1 at its corners on P (corner_shift). The jump enters the system as a
// right-hand side, so no vertex is doubled. y increases to the left of x: (x, y) has the
// surface's orientation, and a map that is periodic in y (the half torus) sees one
// continuous chart. Factorised once per band (stepped if asked); the chart is computed when it is done.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "core/animate/stepped_chart.h"
#include "core/mesh/surface_mesh.h"
#include "core/realize/dirichlet_solver.h"

namespace bcs {

class CylinderParametrisation : public SteppedChart {
 public:
  // `annulus`: a patch with region_shape_problem(annulus, 0, 2) == "". Loop A is the boundary
  // loop with the smallest halfedge id. Throws CoverError for a boundary_face_problem
  // (region_patch.h: such a face would be flat on one straight side) or
  // when the cut meets itself across a face (the band is too thin there), MeshError for a
  // degenerate face.
  CylinderParametrisation(const SurfaceMesh& annulus, Factorise when = Factorise::now);

  bool prepare(double budget_ms) override;
  double prepare_progress() const override;
  bool ready() const override { return !xy_.empty(); }

  // Per patch vertex: (x, y), x in [0, 1], y modulo 1 (about [0, 1) on the loops). InternalError
  // before prepare() finished.
  const std::vector<Eigen::Vector2d>& xy() const;
  // Per patch face and corner: 1 where the corner's y is read as y + 1 (on the cut, right of it).
  const std::vector<std::array<char, 3>>& corner_shift() const { return shift_; }
  const std::vector<int>& cut() const { return cut_; }        // patch vertices of P, from A to B
  const std::vector<int>& loop_a() const { return loop_a_; }  // patch vertices, in increasing y from the cut
  const std::vector<int>& loop_b() const { return loop_b_; }

 private:
  void find_cut(const SurfaceMesh& annulus, const std::vector<double>& length);
  void shift_right_of_cut(const SurfaceMesh& annulus);
  void set_boundary_values(const SurfaceMesh& annulus, const std::vector<std::vector<int>>& loops);
  void set_jump(const SurfaceMesh& annulus, const std::vector<double>& cot);

  std::vector<int> cut_, loop_a_, loop_b_;
  std::vector<std::array<char, 3>> shift_;
  std::vector<char> on_loops_;      // where x is held
  Eigen::MatrixXd values_, rhs_;    // n x 2: x and y
  std::optional<DirichletSolver> solver_x_, solver_y_;  // x held on the loops; y at the cut's start
  std::vector<Eigen::Vector2d> xy_;
};

}  // namespace bcs
