#include "core/realize/dirichlet_solver.h"

#include <numeric>
#include <string>

#include "core/common/error.h"

namespace bcs {

namespace {

int find_root(std::vector<int>& parent, int x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

// Throws unless every connected part of K's graph that has a free vertex has a held one:
// K is positive semidefinite with the constants of each part in its kernel, so K_UU is
// positive definite exactly then.
void require_anchored(const Eigen::SparseMatrix<double>& K, const std::vector<char>& constrained) {
  const int n = static_cast<int>(K.rows());
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  for (int c = 0; c < K.outerSize(); ++c)
    for (Eigen::SparseMatrix<double>::InnerIterator it(K, c); it; ++it)
      parent[find_root(parent, static_cast<int>(it.row()))] = find_root(parent, c);
  std::vector<char> anchored(n, 0);
  for (int v = 0; v < n; ++v)
    if (constrained[v]) anchored[find_root(parent, v)] = 1;
  for (int v = 0; v < n; ++v)
    if (!constrained[v] && !anchored[find_root(parent, v)])
      throw CoverError("the part of the surface holding vertex " + std::to_string(v) +
                       " has no constrained vertex, so its position is not determined: constrain one of its vertices");
}

// K_UU and K_UC (as |U| x n) of K, written column by column into their compressed storage:
// free_index grows with the vertex id, so each column's rows stay sorted (the matrices
// setFromTriplets would make of their entries).
Eigen::SparseMatrix<double> free_block(const Eigen::SparseMatrix<double>& K, const std::vector<int>& free_index, int nu,
                                       Eigen::SparseMatrix<double>& coupling) {
  const int n = static_cast<int>(K.cols());
  Eigen::Index uu = 0, uc = 0;
  for (int c = 0; c < n; ++c)
    for (Eigen::SparseMatrix<double>::InnerIterator it(K, c); it; ++it)
      if (free_index[it.row()] >= 0) ++(free_index[c] >= 0 ? uu : uc);
  Eigen::SparseMatrix<double> A(nu, nu);
  coupling = Eigen::SparseMatrix<double>(nu, n);
  A.resizeNonZeros(uu);
  coupling.resizeNonZeros(uc);
  uu = uc = 0;
  for (int c = 0; c < n; ++c) {
    const bool free_column = free_index[c] >= 0;
    Eigen::SparseMatrix<double>& M = free_column ? A : coupling;
    Eigen::Index& k = free_column ? uu : uc;
    for (Eigen::SparseMatrix<double>::InnerIterator it(K, c); it; ++it)
      if (const int r = free_index[it.row()]; r >= 0) M.innerIndexPtr()[k] = r, M.valuePtr()[k++] = it.value();
    if (free_column) A.outerIndexPtr()[free_index[c] + 1] = static_cast<int>(uu);
    coupling.outerIndexPtr()[c + 1] = static_cast<int>(uc);
  }
  return A;
}

}  // namespace

DirichletSolver::DirichletSolver(const Eigen::SparseMatrix<double>& K, const std::vector<char>& constrained,
                                 Factorise when)
    : n_(static_cast<int>(K.rows())), constrained_(constrained), free_index_(n_, -1) {
  if (K.rows() != K.cols() || static_cast<int>(constrained.size()) != K.rows())
    throw InternalError("DirichletSolver: a " + std::to_string(K.rows()) + " x " + std::to_string(K.cols()) +
                        " matrix with " + std::to_string(constrained.size()) + " constraint flags");
  require_anchored(K, constrained);
  for (int v = 0; v < n_; ++v)
    if (!constrained[v]) {
      free_index_[v] = static_cast<int>(free_.size());
      free_.push_back(v);
    }
  if (free_.empty()) return;
  ldlt_.emplace(free_block(K, free_index_, num_free(), coupling_));
  if (when == Factorise::now) ldlt_->factorise();
}

bool DirichletSolver::prepare(double budget_ms) { return !ldlt_ || ldlt_->done() || ldlt_->step(budget_ms); }
double DirichletSolver::prepare_progress() const { return ready() ? 1.0 : ldlt_->progress(); }
bool DirichletSolver::ready() const { return !ldlt_ || ldlt_->done(); }

Eigen::MatrixXd DirichletSolver::solve(const Eigen::MatrixXd& values, const Eigen::MatrixXd* rhs) const {
  if (values.rows() != n_ || (rhs && (rhs->rows() != n_ || rhs->cols() != values.cols())))
    throw InternalError("DirichletSolver::solve: values or right-hand side of the wrong size");
  Eigen::MatrixXd x = values;
  if (free_.empty()) return x;
  // Constrained rows of `values` only: the coupling has no columns at free vertices.
  Eigen::MatrixXd b = -(coupling_ * values);
  if (rhs)
    for (int r = 0; r < num_free(); ++r) b.row(r) += rhs->row(free_[r]);
  const Eigen::MatrixXd xu = ldlt_->solve(b);
  for (int r = 0; r < num_free(); ++r) x.row(free_[r]) = xu.row(r);
  return x;
}

std::vector<Vec3> DirichletSolver::solve(const std::vector<Vec3>& values, const std::vector<Vec3>* rhs) const {
  const auto as_matrix = [](const std::vector<Vec3>& p) {
    Eigen::MatrixXd m(p.size(), 3);
    for (size_t i = 0; i < p.size(); ++i) m.row(static_cast<Eigen::Index>(i)) = p[i].transpose();
    return m;
  };
  const Eigen::MatrixXd b = rhs ? as_matrix(*rhs) : Eigen::MatrixXd();
  const Eigen::MatrixXd x = solve(as_matrix(values), rhs ? &b : nullptr);
  std::vector<Vec3> out(x.rows());
  for (Eigen::Index i = 0; i < x.rows(); ++i) out[i] = x.row(i).transpose();
  return out;
}

}  // namespace bcs
