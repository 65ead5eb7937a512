#include "core/linalg/stepped_ldlt.h"

#include <chrono>
#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/OrderingMethods>

#include "core/common/error.h"
#include "core/common/stopwatch.h"

namespace bcs {

namespace {
constexpr long long kEntriesBetweenClockReads = 2048;
// A block of a stepped solve: the entries of L read between two reads of the clock (with
// 4 right-hand sides, about 16k complex multiply-adds: tens of microseconds).
constexpr long long kSolveBlockEntries = 4096;

// acc -= a * b, and acc -= conj(a) * b, written out: std::complex's operator* carries the C99
// infinity/NaN recovery (a test and a branch per product), which finite factors never need
// and which keeps the compiler from vectorising the loops below.
inline void sub_product(double& acc, double a, double b) { acc -= a * b; }
inline void sub_conj_product(double& acc, double a, double b) { acc -= a * b; }
inline void sub_product(std::complex<double>& acc, const std::complex<double>& a, const std::complex<double>& b) {
  acc = {acc.real() - (a.real() * b.real() - a.imag() * b.imag()), acc.imag() - (a.real() * b.imag() + a.imag() * b.real())};
}
inline void sub_conj_product(std::complex<double>& acc, const std::complex<double>& a, const std::complex<double>& b) {
  acc = {acc.real() - (a.real() * b.real() + a.imag() * b.imag()), acc.imag() - (a.real() * b.imag() - a.imag() * b.real())};
}
}  // namespace

template <class Scalar>
SteppedLDLT<Scalar>::SteppedLDLT(Matrix A) : A_(std::move(A)), n_(static_cast<int>(A_.rows())) {
  if (A_.rows() != A_.cols()) throw InternalError("SteppedLDLT needs a square matrix");
}

template <class Scalar>
typename SteppedLDLT<Scalar>::Matrix SteppedLDLT<Scalar>::permuted_upper(const Matrix& A) const {
  Matrix C(n_, n_);
  C.template selfadjointView<Eigen::Upper>() = A.template selfadjointView<Eigen::Lower>().twistedBy(P_);
  C.makeCompressed();
  return C;
}

template <class Scalar>
void SteppedLDLT<Scalar>::refactorise(const Matrix& A) {
  if (!analysed_) {
    if (A.rows() != n_ || A.cols() != n_) throw InternalError("SteppedLDLT::refactorise: a matrix of another size");
    A_ = A;
    ordered_ = false;  // ordered for the old pattern
    factorise();
    return;
  }
  Matrix C = permuted_upper(A);
  const bool same = C.rows() == A_.rows() && C.nonZeros() == A_.nonZeros() &&
                    std::equal(C.outerIndexPtr(), C.outerIndexPtr() + n_ + 1, A_.outerIndexPtr()) &&
                    std::equal(C.innerIndexPtr(), C.innerIndexPtr() + C.nonZeros(), A_.innerIndexPtr());
  if (!same) throw InternalError("SteppedLDLT::refactorise: the matrix has another sparsity pattern");
  A_ = std::move(C);
  std::fill(Lnz_.begin(), Lnz_.end(), 0);
  flag_.assign(n_, -1);
  Y_.assign(n_, Scalar(0));
  pattern_.assign(n_, 0);
  row_ = 0;
  factorise();
}

template <class Scalar>
void SteppedLDLT<Scalar>::order() {
  // Fill-reducing ordering on the full pattern.
  Eigen::AMDOrdering<int> amd;
  amd(A_, Pinv_);
  P_ = Pinv_.inverse();
  ordered_ = true;
}

template <class Scalar>
void SteppedLDLT<Scalar>::analyse() {
  // C = P A P^T with its upper part stored.
  A_ = permuted_upper(A_);
  // Elimination tree and the number of entries in each column of L.
  parent_.assign(n_, -1);
  Lnz_.assign(n_, 0);
  flag_.assign(n_, -1);
  row_work_.assign(n_ + 1, 0);
  for (int k = 0; k < n_; ++k) {
    flag_[k] = k;
    row_work_[k + 1] = row_work_[k] + 1;
    for (typename Matrix::InnerIterator it(A_, k); it; ++it) {
      int i = static_cast<int>(it.row());
      if (i >= k) continue;
      for (; flag_[i] != k; i = parent_[i]) {
        if (parent_[i] == -1) parent_[i] = k;
        ++Lnz_[i];
        ++row_work_[k + 1];
        flag_[i] = k;
      }
    }
  }
  Lp_.assign(n_ + 1, 0);
  for (int k = 0; k < n_; ++k) Lp_[k + 1] = Lp_[k] + Lnz_[k];
  Li_.assign(Lp_[n_], 0);
  Lx_.assign(Lp_[n_], Scalar(0));
  D_.assign(n_, 0.0);
  Y_.assign(n_, Scalar(0));
  pattern_.assign(n_, 0);
  std::fill(Lnz_.begin(), Lnz_.end(), 0);
  std::fill(flag_.begin(), flag_.end(), -1);
  analysed_ = true;
}

template <class Scalar>
void SteppedLDLT<Scalar>::factorise_row(int k) {
  // Row k of L by a sparse triangular solve with the rows above (their pattern is the
  // reach of column k of A in the elimination tree).
  Y_[k] = Scalar(0);
  int top = n_;
  flag_[k] = k;
  double diagonal_scale = 0;
  for (typename Matrix::InnerIterator it(A_, k); it; ++it) {
    int i = static_cast<int>(it.row());
    if (i > k) continue;
    Y_[i] += it.value();
    diagonal_scale = std::max(diagonal_scale, std::abs(it.value()));
    int len = 0;
    for (; flag_[i] != k; i = parent_[i]) {
      pattern_[len++] = i;
      flag_[i] = k;
    }
    while (len > 0) pattern_[--top] = pattern_[--len];
  }
  double d = Eigen::numext::real(Y_[k]);
  Y_[k] = Scalar(0);
  for (; top < n_; ++top) {
    const int i = pattern_[top];
    const Scalar yi = Y_[i];
    Y_[i] = Scalar(0);
    const int p2 = Lp_[i] + Lnz_[i];
    // Unrolled: the loop's own counting and branch were a sixth of its instructions.
#pragma GCC unroll 4
    for (int p = Lp_[i]; p < p2; ++p) sub_product(Y_[Li_[p]], Lx_[p], yi);
    const Scalar l_ki = yi / D_[i];  // conj(L(k, i))
    d -= Eigen::numext::real(Eigen::numext::conj(yi) * l_ki);
    Li_[p2] = k;
    Lx_[p2] = Eigen::numext::conj(l_ki);
    ++Lnz_[i];
  }
  if (!(d > 1e-14 * std::max(diagonal_scale, 1e-300)))
    throw InternalError("sparse LDLT: pivot " + std::to_string(k) + " is not positive (" + std::to_string(d) +
                        "): the matrix is singular or not positive definite");
  D_[k] = d;
}

template <class Scalar>
double SteppedLDLT<Scalar>::progress() const {
  if (!analysed_) return 0.0;
  return 0.1 + 0.9 * static_cast<double>(row_work_[row_]) / static_cast<double>(std::max<long long>(row_work_[n_], 1));
}

template <class Scalar>
bool SteppedLDLT<Scalar>::step(double budget_ms) {
  const auto t0 = std::chrono::steady_clock::now();
  if (!ordered_) {  // a unit of its own: half the analysis (a 200k-face Laplacian: 190 M instructions)
    order();
    if (ms_since(t0) >= budget_ms && n_ > 0) return false;
  }
  if (!analysed_) {
    analyse();
    if (ms_since(t0) >= budget_ms && n_ > 0) return false;
  }
  // The clock is read after every few thousand entries of L: late rows (the separators) are
  // dense, so a fixed number of rows could overrun the budget many times over.
  long long since_clock = 0;
  while (row_ < n_) {
    factorise_row(row_);
    since_clock += row_work_[row_ + 1] - row_work_[row_];
    ++row_;
    if (since_clock >= kEntriesBetweenClockReads) {
      since_clock = 0;
      if (ms_since(t0) >= budget_ms) break;
    }
  }
  if (row_ == n_) {  // the work arrays are not needed for solving
    std::vector<Scalar>().swap(Y_);
    std::vector<int>().swap(pattern_);
    std::vector<int>().swap(flag_);
  }
  return row_ == n_;
}

template <class Scalar>
typename SteppedLDLT<Scalar>::Dense SteppedLDLT<Scalar>::solve(const Dense& b) const {
  if (!done()) throw InternalError("SteppedLDLT::solve before the factorisation finished");
  if (b.rows() != n_) throw InternalError("SteppedLDLT::solve: right-hand side of the wrong size");
  if (b.cols() == 1) return solve(Eigen::Matrix<Scalar, Eigen::Dynamic, 1>(b.col(0)));
  // All right-hand sides together, row-major, so each entry of L is read once per pass.
  Rows x = P_ * b;
  for (Pass pass : {Pass::forward, Pass::diagonal, Pass::backward}) substitute(pass, x.data(), x.cols(), 0, n_);
  return Pinv_ * Dense(x);
}

template <class Scalar>
Eigen::Matrix<Scalar, Eigen::Dynamic, 1> SteppedLDLT<Scalar>::solve(const Eigen::Matrix<Scalar, Eigen::Dynamic, 1>& b) const {
  if (!done()) throw InternalError("SteppedLDLT::solve before the factorisation finished");
  if (b.rows() != n_) throw InternalError("SteppedLDLT::solve: right-hand side of the wrong size");
  Eigen::Matrix<Scalar, Eigen::Dynamic, 1> x = P_ * b;
  for (Pass pass : {Pass::forward, Pass::diagonal, Pass::backward}) substitute(pass, x.data(), 1, 0, n_);
  return Pinv_ * x;
}

template <class Scalar>
void SteppedLDLT<Scalar>::substitute(Pass pass, Scalar* v, Eigen::Index width, int j0, int j1) const {
  switch (width) {  // a fixed width lets the compiler unroll the inner loops
    case 1: substitute<1>(pass, v, 1, j0, j1); break;
    case 2: substitute<2>(pass, v, 2, j0, j1); break;
    case 4: substitute<4>(pass, v, 4, j0, j1); break;
    case 6: substitute<6>(pass, v, 6, j0, j1); break;
    case 8: substitute<8>(pass, v, 8, j0, j1); break;
    default: substitute<0>(pass, v, width, j0, j1);
  }
}

template <class Scalar>
template <int Width>
void SteppedLDLT<Scalar>::substitute(Pass pass, Scalar* v, Eigen::Index width, int j0, int j1) const {
  const int* Li = Li_.data();
  const Scalar* Lx = Lx_.data();
  if (pass == Pass::diagonal) {
    for (int j = j0; j < j1; ++j)
      for (Eigen::Index c = 0; c < width; ++c) v[j * width + c] /= D_[j];
    return;
  }
  if constexpr (Width == 0) {
    const Eigen::Index m = width;
    if (pass == Pass::forward) {
      for (int j = j0; j < j1; ++j) {  // L z = b
        const Scalar* xj = v + j * m;
        for (int p = Lp_[j]; p < Lp_[j + 1]; ++p) {
          Scalar* xr = v + static_cast<Eigen::Index>(Li[p]) * m;
          const Scalar l = Lx[p];
          for (Eigen::Index c = 0; c < m; ++c) sub_product(xr[c], l, xj[c]);
        }
      }
    } else {
      for (int j = j1 - 1; j >= j0; --j) {  // L^H x = z / D
        Scalar* xj = v + j * m;
        for (int p = Lp_[j]; p < Lp_[j + 1]; ++p) {
          const Scalar* xr = v + static_cast<Eigen::Index>(Li[p]) * m;
          const Scalar l = Lx[p];
          for (Eigen::Index c = 0; c < m; ++c) sub_conj_product(xj[c], l, xr[c]);
        }
      }
    }
  } else if (pass == Pass::forward) {
    // Row j held in registers: through the pointers the compiler must assume that a store to
    // row Li[p] may change row j, and would read it again after each one.
    for (int j = j0; j < j1; ++j) {  // L z = b
      Scalar xj[Width];
      for (int c = 0; c < Width; ++c) xj[c] = v[j * Width + c];
      for (int p = Lp_[j]; p < Lp_[j + 1]; ++p) {
        Scalar* xr = v + static_cast<Eigen::Index>(Li[p]) * Width;
        const Scalar l = Lx[p];
        for (int c = 0; c < Width; ++c) sub_product(xr[c], l, xj[c]);
      }
    }
  } else {
    for (int j = j1 - 1; j >= j0; --j) {  // L^H x = z / D
      Scalar acc[Width];
      for (int c = 0; c < Width; ++c) acc[c] = v[j * Width + c];
      for (int p = Lp_[j]; p < Lp_[j + 1]; ++p) {
        const Scalar* xr = v + static_cast<Eigen::Index>(Li[p]) * Width;
        const Scalar l = Lx[p];
        for (int c = 0; c < Width; ++c) sub_conj_product(acc[c], l, xr[c]);
      }
      for (int c = 0; c < Width; ++c) v[j * Width + c] = acc[c];
    }
  }
}

template <class Scalar>
int SteppedLDLT<Scalar>::solve_block_end(Pass pass, int from) const {
  if (pass == Pass::diagonal) return static_cast<int>(std::min<long long>(n_, from + kSolveBlockEntries));
  long long entries = 0;
  int r = from;
  while (r < n_ && entries < kSolveBlockEntries) {
    const int j = pass == Pass::forward ? r : n_ - 1 - r;
    entries += 1 + Lp_[j + 1] - Lp_[j];
    ++r;
  }
  return r;
}

template <class Scalar>
SteppedLDLT<Scalar>::SteppedSolve::SteppedSolve(const SteppedLDLT& ldlt, const Dense& b) : ldlt_(&ldlt) {
  if (!ldlt.done()) throw InternalError("SteppedLDLT::solve before the factorisation finished");
  if (b.rows() != ldlt.n_) throw InternalError("SteppedLDLT::solve: right-hand side of the wrong size");
  x_ = ldlt.P_ * b;
  if (ldlt.n_ == 0) pass_ = Pass::done;
}

template <class Scalar>
bool SteppedLDLT<Scalar>::SteppedSolve::step(double budget_ms) {
  const auto t0 = std::chrono::steady_clock::now();
  const int n = ldlt_->n_;
  while (pass_ != Pass::done) {
    const int end = ldlt_->solve_block_end(pass_, row_);
    if (pass_ == Pass::backward) ldlt_->substitute(pass_, x_.data(), x_.cols(), n - end, n - row_);
    else ldlt_->substitute(pass_, x_.data(), x_.cols(), row_, end);
    row_ = end;
    if (row_ == n) {
      pass_ = static_cast<Pass>(static_cast<int>(pass_) + 1);
      row_ = 0;
    }
    if (ms_since(t0) >= budget_ms) break;
  }
  return done();
}

template <class Scalar>
double SteppedLDLT<Scalar>::SteppedSolve::progress() const {
  // Each substitution reads L once (its entries plus one per row); the diagonal is one per row.
  const SteppedLDLT& L = *ldlt_;
  const double n = L.n_, entries = L.Lp_[L.n_] + n, total = 2 * entries + n;
  if (pass_ == Pass::done || total == 0) return 1.0;
  if (pass_ == Pass::forward) return (L.Lp_[row_] + row_) / total;
  if (pass_ == Pass::diagonal) return (entries + row_) / total;
  return (entries + n + L.Lp_[L.n_] - L.Lp_[L.n_ - row_] + row_) / total;
}

template <class Scalar>
typename SteppedLDLT<Scalar>::Dense SteppedLDLT<Scalar>::SteppedSolve::result() const {
  if (!done()) throw InternalError("SteppedLDLT::SteppedSolve::result before the solve finished");
  return ldlt_->Pinv_ * Dense(x_);
}

template <class Scalar>
void SteppedLDLT<Scalar>::SteppedSolve::result(Dense& out) const {
  if (!done()) throw InternalError("SteppedLDLT::SteppedSolve::result before the solve finished");
  out.resize(x_.rows(), x_.cols());  // a no-op when it has the size
  const auto& to = ldlt_->Pinv_.indices();  // (Pinv x).row(to[i]) = x.row(i)
  for (Eigen::Index c = 0; c < x_.cols(); ++c)
    for (Eigen::Index i = 0; i < x_.rows(); ++i) out(to[i], c) = x_(i, c);
}

template class SteppedLDLT<double>;
template class SteppedLDLT<std::complex<double>>;

}  // namespace bcs
