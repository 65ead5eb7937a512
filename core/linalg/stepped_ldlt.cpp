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
// An analysis unit: entries of A read or steps up the elimination tree (about 10-30 us), and
// entries of L allocated and first touched (about 0.2 ms).
constexpr long long kEntriesPerAnalysisUnit = 8192;
constexpr long long kEntriesPerAllocationUnit = 1 << 16;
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
SteppedLDLT<Scalar>::SteppedLDLT(Matrix A, OrderingOptions ordering)
    : A_(std::move(A)), n_(static_cast<int>(A_.rows())), ordering_options_(ordering) {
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
    ordering_.reset();
    permuted_ = Matrix();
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
  if (n_ <= ordering_options_.dissect_above) {
    Eigen::AMDOrdering<int> amd;
    amd(A_, Pinv_);
  } else if (!ordering_) {  // a unit: the graph (a 200k-face Laplacian: about 5 ms)
    ordering_ = std::make_unique<SteppedOrdering>(A_, ordering_options_);
    return;
  } else {
    if (!ordering_->step(0.0)) return;  // one unit
    Pinv_ = ordering_->order();
    ordering_.reset();
  }
  P_ = Pinv_.inverse();
  ordered_ = true;
  start_analysis();
}

template <class Scalar>
void SteppedLDLT<Scalar>::start_analysis() {
  stage_ = Stage::permute_count;
  cursor_ = 0;
  next_.assign(n_, 0);
}

// P A P^T with its upper part stored, entry for entry what Eigen's permute_symm_to_symm
// (permuted_upper) builds: refactorise() compares the two patterns, and the factor's rounding
// depends on the order of each column's entries. First the entries per column of the result.
template <class Scalar>
void SteppedLDLT<Scalar>::permute_count() {
  const int* perm = P_.indices().data();
  long long work = 0;
  for (; cursor_ < n_ && work < kEntriesPerAnalysisUnit; ++cursor_) {
    const int j = cursor_, jp = perm[j];
    for (typename Matrix::InnerIterator it(A_, j); it; ++it, ++work) {
      const int i = static_cast<int>(it.index());
      if (i < j) continue;  // the lower part is read
      ++next_[std::max(perm[i], jp)];
    }
  }
  if (cursor_ < n_) return;
  permuted_ = Matrix(n_, n_);
  int* outer = permuted_.outerIndexPtr();
  outer[0] = 0;
  for (int j = 0; j < n_; ++j) outer[j + 1] = outer[j] + next_[j];
  permuted_.resizeNonZeros(outer[n_]);
  for (int j = 0; j < n_; ++j) next_[j] = outer[j];
  stage_ = Stage::permute_fill;
  cursor_ = 0;
}

template <class Scalar>
void SteppedLDLT<Scalar>::permute_fill() {
  const int* perm = P_.indices().data();
  int* inner = permuted_.innerIndexPtr();
  Scalar* value = permuted_.valuePtr();
  long long work = 0;
  for (; cursor_ < n_ && work < kEntriesPerAnalysisUnit; ++cursor_) {
    const int j = cursor_, jp = perm[j];
    for (typename Matrix::InnerIterator it(A_, j); it; ++it, ++work) {
      const int i = static_cast<int>(it.index());
      if (i < j) continue;
      const int ip = perm[i];
      const int k = next_[std::max(ip, jp)]++;
      inner[k] = std::min(ip, jp);
      value[k] = ip > jp ? Eigen::numext::conj(it.value()) : it.value();  // A(j, i) = conj(A(i, j))
    }
  }
  if (cursor_ < n_) return;
  A_ = std::move(permuted_);
  permuted_ = Matrix();
  std::vector<int>().swap(next_);
  parent_.assign(n_, -1);
  Lnz_.assign(n_, 0);
  flag_.assign(n_, -1);
  row_work_.assign(n_ + 1, 0);
  stage_ = Stage::count_columns;
  cursor_ = 0;
}

// The elimination tree and the number of entries in each column of L, rows k of L in order:
// the walks up the tree from row k's entries are the work counted.
template <class Scalar>
void SteppedLDLT<Scalar>::count_columns() {
  long long work = 0;
  for (; cursor_ < n_ && work < kEntriesPerAnalysisUnit; ++cursor_) {
    const int k = cursor_;
    flag_[k] = k;
    row_work_[k + 1] = row_work_[k] + 1;
    for (typename Matrix::InnerIterator it(A_, k); it; ++it) {
      int i = static_cast<int>(it.row());
      ++work;
      if (i >= k) continue;
      for (; flag_[i] != k; i = parent_[i]) {
        if (parent_[i] == -1) parent_[i] = k;
        ++Lnz_[i];
        ++row_work_[k + 1];
        flag_[i] = k;
      }
    }
    work += row_work_[k + 1] - row_work_[k];
  }
  if (cursor_ < n_) return;
  Lp_.assign(n_ + 1, 0);
  for (int k = 0; k < n_; ++k) Lp_[k + 1] = Lp_[k] + Lnz_[k];
  std::vector<int>().swap(Li_);
  std::vector<Scalar>().swap(Lx_);
  Li_.reserve(Lp_[n_]);
  Lx_.reserve(Lp_[n_]);
  stage_ = Stage::allocate;
  cursor_ = 0;
}

template <class Scalar>
void SteppedLDLT<Scalar>::allocate() {
  const std::size_t total = static_cast<std::size_t>(Lp_[n_]);
  const std::size_t size = std::min(total, Lx_.size() + static_cast<std::size_t>(kEntriesPerAllocationUnit));
  Li_.resize(size, 0);  // within the capacity reserved: no reallocation
  Lx_.resize(size, Scalar(0));
  if (size < total) return;
  D_.assign(n_, 0.0);
  Y_.assign(n_, Scalar(0));
  pattern_.assign(n_, 0);
  std::fill(Lnz_.begin(), Lnz_.end(), 0);
  std::fill(flag_.begin(), flag_.end(), -1);
  analysed_ = true;
}

template <class Scalar>
void SteppedLDLT<Scalar>::analyse_unit() {
  switch (stage_) {
    case Stage::permute_count: permute_count(); break;
    case Stage::permute_fill: permute_fill(); break;
    case Stage::count_columns: count_columns(); break;
    case Stage::allocate: allocate(); break;
  }
}

template <class Scalar>
double SteppedLDLT<Scalar>::analysis_progress() const {
  if (analysed_) return 1.0;
  if (!ordered_) return 0.0;
  const double share = stage_ == Stage::allocate
                           ? static_cast<double>(Lx_.size()) / static_cast<double>(std::max(Lp_[n_], 1))
                           : static_cast<double>(cursor_) / static_cast<double>(std::max(n_, 1));
  return (static_cast<int>(stage_) + share) / 4.0;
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
  if (!analysed_) {
    const double ordering = ordered_ ? 1.0 : ordering_ ? ordering_->progress() : 0.0;
    return 0.05 * ordering + 0.05 * analysis_progress();
  }
  return 0.1 + 0.9 * static_cast<double>(row_work_[row_]) / static_cast<double>(std::max<long long>(row_work_[n_], 1));
}

template <class Scalar>
bool SteppedLDLT<Scalar>::step(double budget_ms) {
  const auto t0 = std::chrono::steady_clock::now();
  if (!ordered_) {
    do order();
    while (!ordered_ && ms_since(t0) < budget_ms);
    if (ms_since(t0) >= budget_ms && n_ > 0) return false;
  }
  if (!analysed_) {
    do analyse_unit();
    while (!analysed_ && !(ms_since(t0) >= budget_ms && n_ > 0));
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
