#include "core/linalg/thin_block.h"

#include "core/common/error.h"

namespace bcs {

namespace {
constexpr int W = kThinWidth;
using C = std::complex<double>;

void check_block(const Eigen::MatrixXcd& A, Eigen::Index rows) {
  if (A.cols() != W || A.rows() != rows) throw InternalError("thin block products need n x 4 blocks of one size");
}

// conj(a) b summed over the rows into (re, im), for the pairs (i, j) with j >= i when
// `hermitian`, else all of them (the diagonal of a Hermitian one is real: its imaginary
// parts are rounding).
template <bool hermitian>
ThinSmall gram(const Eigen::MatrixXcd& A, const Eigen::VectorXd& w, const Eigen::MatrixXcd& B) {
  const Eigen::Index n = A.rows();
  check_block(A, n);
  check_block(B, n);
  if (w.size() != n) throw InternalError("thin block products: one weight per row");
  double re[W][W] = {}, im[W][W] = {};
  const C* a = A.data();
  const C* b = B.data();
  for (Eigen::Index f = 0; f < n; ++f) {
    double br[W], bi[W];
    for (int j = 0; j < W; ++j) {
      const C x = b[j * n + f];
      br[j] = w[f] * x.real(), bi[j] = w[f] * x.imag();
    }
    for (int i = 0; i < W; ++i) {
      const double ar = a[i * n + f].real(), ai = a[i * n + f].imag();
      for (int j = hermitian ? i : 0; j < W; ++j) {
        re[i][j] += ar * br[j] + ai * bi[j];
        im[i][j] += ar * bi[j] - ai * br[j];
      }
    }
  }
  ThinSmall G;
  for (int i = 0; i < W; ++i)
    for (int j = 0; j < W; ++j) G(i, j) = !hermitian || j > i ? C(re[i][j], im[i][j]) : j == i ? C(re[i][i], 0) : C(re[j][i], -im[j][i]);
  return G;
}
}  // namespace

ThinSmall weighted_gram(const Eigen::MatrixXcd& A, const Eigen::VectorXd& w, const Eigen::MatrixXcd& B) {
  return gram<false>(A, w, B);
}

ThinSmall weighted_gram(const Eigen::MatrixXcd& A, const Eigen::VectorXd& w) { return gram<true>(A, w, A); }

void times_small(Eigen::MatrixXcd& A, const ThinSmall& S, bool upper) {
  const Eigen::Index n = A.rows();
  check_block(A, n);
  double sr[W][W], si[W][W];
  for (int i = 0; i < W; ++i)
    for (int j = 0; j < W; ++j) {
      const bool zero = upper && i > j;
      sr[i][j] = zero ? 0.0 : S(i, j).real(), si[i][j] = zero ? 0.0 : S(i, j).imag();
    }
  C* a = A.data();
  for (Eigen::Index f = 0; f < n; ++f) {
    double ar[W], ai[W], outr[W] = {}, outi[W] = {};
    for (int i = 0; i < W; ++i) ar[i] = a[i * n + f].real(), ai[i] = a[i * n + f].imag();
    if (upper) {
      for (int j = 0; j < W; ++j)
        for (int i = 0; i <= j; ++i) {
          outr[j] += ar[i] * sr[i][j] - ai[i] * si[i][j];
          outi[j] += ar[i] * si[i][j] + ai[i] * sr[i][j];
        }
    } else {
      for (int i = 0; i < W; ++i)
        for (int j = 0; j < W; ++j) {
          outr[j] += ar[i] * sr[i][j] - ai[i] * si[i][j];
          outi[j] += ar[i] * si[i][j] + ai[i] * sr[i][j];
        }
    }
    for (int j = 0; j < W; ++j) a[j * n + f] = C(outr[j], outi[j]);
  }
}

}  // namespace bcs
