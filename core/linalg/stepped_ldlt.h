#pragma once
// Sparse LDL^H factorisation of a symmetric (real) or Hermitian (complex) positive definite
// matrix that can be computed in steps, so an interactive caller can factorise a large
// matrix a few milliseconds at a time and show progress in between. The method is the
// classic up-looking one (T. Davis, "Algorithm 849: a concise sparse Cholesky
// factorization package", 2005): an AMD fill-reducing ordering (Eigen's; for a large matrix
// a dissection into pieces that Eigen's AMD orders one at a time, stepped_ordering.h), the
// elimination tree and column counts, then one row of L per numeric step. The result does not
// depend on how the work was split.
//
// Usage: construct (stores the matrix), call step(budget_ms) until it returns true, then
// solve. solve() before that throws InternalError; so does a non-positive pivot (the matrix
// was not positive definite: a bug in the caller's assembly, or a singular system).
#include <complex>
#include <limits>
#include <memory>
#include <vector>

#include <Eigen/Dense>
#include <Eigen/Sparse>

#include "core/linalg/stepped_ordering.h"

namespace bcs {

// For the solvers built on it: factorise in the constructor, or leave it to prepare() steps.
enum class Factorise { now, in_steps };

template <class Scalar>
class SteppedLDLT {
 public:
  using Matrix = Eigen::SparseMatrix<Scalar>;
  using Dense = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  using Rows = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  // The passes of a solve: L z = P b, y = D^-1 z, L^H x = y (then x is permuted back).
  enum class Pass { forward, diagonal, backward, done };

  // `ordering`: above its dissect_above unknowns the ordering is a SteppedOrdering, in units
  // of 15 ms at most natively at 200k faces (bench/README.md); at or below, one call of
  // Eigen's AMD, as for any small mesh.
  explicit SteppedLDLT(Matrix A, OrderingOptions ordering = {});
  // Runs the next part of the work for about budget_ms, at least one unit. The units, each a
  // few thousand entries' work: the ordering, then the symbolic analysis (P A P^T by blocks of
  // columns, counted then filled; the elimination tree and column counts by blocks of rows;
  // L's arrays by blocks), then rows of L in blocks. Returns true once factorised. Neither the
  // factor nor any solve depends on the budgets.
  bool step(double budget_ms);
  bool done() const { return row_ == n_ && analysed_; }
  // Share of the work done: the ordering and the analysis a twentieth each (by their units'
  // shares), rows weighted by their entries. Never decreases.
  double progress() const;
  void factorise() { step(std::numeric_limits<double>::infinity()); }
  // Factorises `A` at once, reusing the ordering and symbolic analysis when it has the
  // pattern of the matrix already analysed (new values only: a re-weighted Laplacian).
  // Throws InternalError for a matrix of another size or pattern.
  void refactorise(const Matrix& A);

  Dense solve(const Dense& b) const;  // one column per right-hand side
  Eigen::Matrix<Scalar, Eigen::Dynamic, 1> solve(const Eigen::Matrix<Scalar, Eigen::Dynamic, 1>& b) const;

  // A solve run in pieces of about budget_ms each (the forward substitution, the diagonal and
  // the backward substitution, over blocks of rows), for a caller that must not block for a
  // whole solve: a 200k-face connection Laplacian's solve on 4 columns is 50 to 90 ms. Its
  // result equals solve(b) bit for bit whatever the budgets: the same operations in the same
  // order. The factorisation must outlive it and not change while it runs.
  class SteppedSolve {
   public:
    // Throws InternalError like solve() (not factorised, or b of the wrong size).
    SteppedSolve(const SteppedLDLT& ldlt, const Dense& b);
    // Runs the next blocks of rows for about budget_ms (at least one); true once solved.
    bool step(double budget_ms);
    bool done() const { return pass_ == Pass::done; }
    double progress() const;  // 0 .. 1, by the entries of L read
    Dense result() const;     // the solution; InternalError before done()
    // The same into `out`, reusing its storage when it has the size (fresh pages of a
    // 200k x 4 complex block cost milliseconds).
    void result(Dense& out) const;

   private:
    const SteppedLDLT* ldlt_;
    Rows x_;  // the right-hand sides, permuted, row by row: solved in place
    Pass pass_ = Pass::forward;
    int row_ = 0;  // rows of the current pass done (the backward pass counts from the last row)
  };
  SteppedSolve start_solve(const Dense& b) const { return SteppedSolve(*this, b); }
  long long nonzeros() const { return analysed_ ? static_cast<long long>(Lp_[n_]) : 0; }

 private:
  void order();          // a unit of the fill-reducing ordering P; sets ordered_ after the last
  void analyse_unit();   // the next unit of the analysis; sets analysed_ after the last
  void start_analysis();
  void permute_count();  // P A P^T (as permuted_upper's) in two passes over blocks of A's columns
  void permute_fill();
  void count_columns();  // the elimination tree and column counts, a block of rows of L
  void allocate();       // L's arrays, a block at a time (their first touch is most of the cost)
  double analysis_progress() const;
  Matrix permuted_upper(const Matrix& A) const;  // P A P^T, upper part (A's lower part read)
  // Rows [j0, j1) of one pass (the backward one from j1 - 1 down to j0) on the `width`
  // right-hand sides stored row by row in v; substitute<Width> with the width fixed (0: any).
  void substitute(Pass pass, Scalar* v, Eigen::Index width, int j0, int j1) const;
  template <int Width>
  void substitute(Pass pass, Scalar* v, Eigen::Index width, int j0, int j1) const;
  // The end of the block of rows from `from` in `pass` that reads about kSolveBlockEntries
  // entries of L (at least one row).
  int solve_block_end(Pass pass, int from) const;
  void factorise_row(int k);

  Matrix A_;  // the input, then (after analyse) P A P^T, upper part used
  int n_ = 0, row_ = 0;
  bool ordered_ = false, analysed_ = false;
  OrderingOptions ordering_options_;
  std::unique_ptr<SteppedOrdering> ordering_;  // a large matrix's ordering while it is computed
  // The analysis in units: its stage, how far into it (columns, rows or entries), and P A P^T
  // while it is built.
  enum class Stage { permute_count, permute_fill, count_columns, allocate };
  Stage stage_ = Stage::permute_count;
  int cursor_ = 0;
  Matrix permuted_;
  std::vector<int> next_;  // where each column of permuted_ is filled next
  Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> P_, Pinv_;
  std::vector<int> parent_, Lp_, Li_, Lnz_, flag_, pattern_;
  std::vector<long long> row_work_;  // prefix sums of the entries per row of L (+1 for D)
  std::vector<Scalar> Lx_, Y_;
  std::vector<double> D_;
};

extern template class SteppedLDLT<double>;
extern template class SteppedLDLT<std::complex<double>>;

}  // namespace bcs
