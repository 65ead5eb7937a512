#pragma once
// Harmonic interpolation with Dirichlet constraints, the one linear solver of the
// realizations (Laplacian layer connection, deformation, inflation animations): given a
// symmetric positive semidefinite n x n matrix K (cotan_laplacian.h, possibly plus a
// diagonal mass term) and a set C of constrained vertices, it finds x with
//     x_C = values_C,   (K x)_U = rhs_U   on the free vertices U,
// i.e. the minimiser of x^T K x / 2 - rhs^T x with x_C held. K_UU is factorised once per
// constraint set (stepped, so a caller can spread it over frames); each solve is then a
// back-substitution: new constrained values or right-hand sides never refactorise.
//
// Values and right-hand sides are n x c (one row per vertex, c columns: 3 for positions, one
// per handle for weights); rows of `values` at free vertices and rows of `rhs` at
// constrained vertices are ignored. Throws CoverError (one line) when a connected part of
// K's graph has free vertices but no constrained one (its solution would not be unique), and
// InternalError for sizes that do not match or a solve before prepare() finished.
#include <optional>
#include <vector>

#include <Eigen/Dense>
#include <Eigen/Sparse>

#include "core/linalg/stepped_ldlt.h"
#include "core/mesh/vec3.h"

namespace bcs {

class DirichletSolver {
 public:
  // `constrained`: per vertex, non-zero = held. The matrix is copied (its free block).
  DirichletSolver(const Eigen::SparseMatrix<double>& K, const std::vector<char>& constrained,
                  Factorise when = Factorise::now);
  // Factorises for about budget_ms; true once ready (always true when nothing is free).
  bool prepare(double budget_ms);
  double prepare_progress() const;
  bool ready() const;

  int size() const { return n_; }
  int num_free() const { return static_cast<int>(free_.size()); }
  const std::vector<char>& constrained() const { return constrained_; }

  Eigen::MatrixXd solve(const Eigen::MatrixXd& values, const Eigen::MatrixXd* rhs = nullptr) const;
  // The same for positions (3 columns).
  std::vector<Vec3> solve(const std::vector<Vec3>& values, const std::vector<Vec3>* rhs = nullptr) const;

 private:
  int n_ = 0;
  std::vector<char> constrained_;
  std::vector<int> free_;          // free vertex ids, in order
  std::vector<int> free_index_;    // per vertex: its row in K_UU, -1 when constrained
  Eigen::SparseMatrix<double> coupling_;  // K_UC as |U| x n (columns of free vertices empty)
  std::optional<SteppedLDLT<double>> ldlt_;  // of K_UU; none when nothing is free
};

}  // namespace bcs
