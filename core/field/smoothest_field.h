#pragma once
// The globally smoothest N-RoSy field (Knoeppel, Crane, Pinkall, Schroeder 2013): with the
// power representation z_f = exp(i N angle_f), minimise sum over interior edges of
// |z_g - exp(i N transport) z_f|^2 subject to sum area_f |z_f|^2 = 1, i.e. the smallest
// eigenvector of the face connection Laplacian, by inverse iteration on one sparse complex
// LDLT factorisation. Singularities fall wherever the optimum puts them.
//
// SmoothestFieldSolver does the same in steps (prepare() factorises a few milliseconds at a
// time when built with Factorise::in_steps, each iterate() is one block iteration and
// iterate_for() a few milliseconds of one), so an interactive caller can show progress
// between them; smoothest_field() runs it to the end.
#include <memory>

#include "core/field/rosy_field.h"
#include "core/linalg/stepped_ldlt.h"

namespace bcs {

struct SmoothestFieldStats {
  int iterations = 0;
  double eigenvalue = 0;  // Rayleigh quotient of the result
};

class SmoothestFieldSolver {
 public:
  static constexpr int kMaxIterations = 25;
  // Throws FieldError for a bad N, InternalError if the factorisation fails. With
  // Factorise::in_steps the set-up too is left to prepare(): `mesh` and `transport` must
  // outlive it until set_up().
  SmoothestFieldSolver(const SurfaceMesh& mesh, const std::vector<double>& transport, int N,
                       Factorise when = Factorise::now);
  ~SmoothestFieldSolver();
  // Sets up (the edges' rotations, the connection Laplacian, the start block, in blocks of
  // rows), then factorises, for about budget_ms more; true once factorised.
  bool prepare(double budget_ms);
  bool set_up() const;
  double setup_progress() const;    // 0 .. 1 of the set-up
  double prepare_progress() const;  // 0 .. 1 of the factorisation
  // One block iteration (factorising first if needed); returns true once converged (energy
  // stable to 1e-4) or out of iterations.
  bool iterate();
  // The same iteration in pieces of about budget_ms (at least one: a part of the factorisation
  // or of the block solve, or one pass of the Rayleigh-Ritz products); it stops at the end of
  // an iteration, so a call never runs into the next one. Returns true once converged. The
  // iterates do not depend on how the work was split (bit for bit).
  bool iterate_for(double budget_ms);
  // The iteration in progress: the share of its block solve done (0 before it starts), and
  // whether only the Rayleigh-Ritz products are left.
  double solve_progress() const;
  bool solved() const;
  RosyField field() const;  // of the current iterate
  SmoothestFieldStats stats() const { return {iterations_, lambda_}; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int N_;
  int iterations_ = 0;
  double lambda_ = 0, prev_ = -1;
  bool done_ = false;
};

RosyField smoothest_field(const SurfaceMesh& mesh, const FaceFrames& frames, const std::vector<double>& transport,
                          int N, SmoothestFieldStats* stats = nullptr);

}  // namespace bcs
