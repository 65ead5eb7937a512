#pragma once
// The globally smoothest N-RoSy field (Knoeppel, Crane, Pinkall, Schroeder 2013): with the
// power representation z_f = exp(i N angle_f), minimise sum over interior edges of
// |z_g - exp(i N transport) z_f|^2 subject to sum area_f |z_f|^2 = 1, i.e. the smallest
// eigenvector of the face connection Laplacian A (A z = lambda M z, M the face areas).
// Singularities fall wherever the optimum puts them.
//
// Method: one sparse complex LDLT factorisation of A, then Lanczos on A^-1 M in the M inner
// product (shift-invert), with full re-orthogonalisation and a thick restart that keeps the
// basis at most kBasis vectors (memory: kBasis + 1 face vectors). It stops once the top Ritz
// pair's relative eigen-residual ||A^-1 M y - y / lambda||_M / (||y||_M / lambda) is at most
// kTolerance: the eigenvalue is then the smallest to about 1e-12 relative, and even a nearly
// degenerate pair (a torus of revolution: lambda2 / lambda1 - 1 = 8e-4 at 40k faces) is told
// apart. Each step costs one single-column solve.
//
// SmoothestFieldSolver does the same in steps (prepare() factorises a few milliseconds at a
// time when built with Factorise::in_steps, each iterate() is one Lanczos step), so an
// interactive caller can show progress between them; smoothest_field() runs it to the end.
#include <complex>
#include <memory>
#include <vector>

#include "core/field/rosy_field.h"
#include "core/linalg/stepped_ldlt.h"

namespace bcs {

struct SmoothestFieldStats {
  int iterations = 0;      // Lanczos steps, one solve each
  double eigenvalue = 0;   // Ritz value of the result (its Rayleigh quotient to rounding)
  double residual = 0;     // its relative eigen-residual, as in the header
};

class SmoothestFieldSolver {
 public:
  // Measured (bench/README.md): 6 to 29 steps on the
  // primitives at 1k to 40k faces, N = 1 to 100. The cap only stops a stalled run.
  static constexpr int kMaxIterations = 80;
  static constexpr int kBasis = 20, kKeep = 6;
  static constexpr double kTolerance = 1e-6;
  // Throws FieldError for a bad N, InternalError if the factorisation fails.
  SmoothestFieldSolver(const SurfaceMesh& mesh, const std::vector<double>& transport, int N,
                       Factorise when = Factorise::now);
  ~SmoothestFieldSolver();
  // Factorises for about budget_ms more; true once factorised.
  bool prepare(double budget_ms);
  double prepare_progress() const;
  // One Lanczos step (factorising first if needed); returns true once converged (residual at
  // most kTolerance) or out of iterations.
  bool iterate();
  RosyField field() const;  // of the current iterate
  // The current iterate's power representation z_f (M-normalised, any global phase).
  std::vector<std::complex<double>> power_vector() const;
  SmoothestFieldStats stats() const { return {iterations_, lambda_, residual_}; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int N_;
  int iterations_ = 0;
  double lambda_ = 0, residual_ = 0;
  bool done_ = false;
};

RosyField smoothest_field(const SurfaceMesh& mesh, const FaceFrames& frames, const std::vector<double>& transport,
                          int N, SmoothestFieldStats* stats = nullptr);

}  // namespace bcs
