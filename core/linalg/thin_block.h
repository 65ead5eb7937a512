#pragma once
// Products of a thin complex block (n x 4, column-major: the smoothest field's block of
// iterates) with another such block or with a 4 x 4 matrix, each in one pass over the rows with
// the complex products written out. Eigen's lazy products on these dynamic thin shapes spent 18
// to 44 instructions per complex multiply-add (1.2G of the smoothest field's 4.78G at 40k
// faces); these spend about 8 to 13. The sums are taken in row order, so results equal
// Eigen's to rounding (a few ulps relative), not bit for bit.
#include <complex>

#include <Eigen/Dense>

namespace bcs {

constexpr int kThinWidth = 4;
using ThinSmall = Eigen::Matrix<std::complex<double>, kThinWidth, kThinWidth>;

// A^H diag(w) B for n x kThinWidth blocks A, B and n weights w.
ThinSmall weighted_gram(const Eigen::MatrixXcd& A, const Eigen::VectorXd& w, const Eigen::MatrixXcd& B);
// The Hermitian A^H diag(w) A: the upper triangle summed, the lower one its conjugate.
ThinSmall weighted_gram(const Eigen::MatrixXcd& A, const Eigen::VectorXd& w);
// A <- A S; `upper`: S is upper triangular (its lower entries are not read).
void times_small(Eigen::MatrixXcd& A, const ThinSmall& S, bool upper = false);

}  // namespace bcs
