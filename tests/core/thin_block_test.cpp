#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/common/error.h"
#include "core/linalg/thin_block.h"

using namespace bcs;

namespace {
// Random blocks of an awkward length (not a multiple of any unrolling), entries spread over a
// few orders of magnitude as the smoothest field's iterates are.
Eigen::MatrixXcd block(Eigen::Index n, unsigned seed) {
  std::srand(seed);
  Eigen::MatrixXcd A = Eigen::MatrixXcd::Random(n, kThinWidth);
  for (Eigen::Index f = 0; f < n; ++f) A.row(f) *= std::pow(10.0, (f % 7) - 3.0);
  return A;
}

double relative(const Eigen::MatrixXcd& got, const Eigen::MatrixXcd& want) { return (got - want).norm() / want.norm(); }
}  // namespace

// The smoothest field's iterates must not change beyond rounding when its block products are
// taken by these kernels instead of Eigen's.
TEST(ThinBlock, ProductsEqualEigensToRounding) {
  const Eigen::Index n = 1003;
  const Eigen::MatrixXcd A = block(n, 1), B = block(n, 2);
  const Eigen::VectorXd w = Eigen::VectorXd::Random(n).cwiseAbs() + Eigen::VectorXd::Constant(n, 0.1);
  EXPECT_LT(relative(weighted_gram(A, w, B), A.adjoint() * w.asDiagonal() * B), 1e-14);
  const ThinSmall H = weighted_gram(A, w);
  EXPECT_LT(relative(H, A.adjoint() * w.asDiagonal() * A), 1e-14);
  EXPECT_EQ(H, ThinSmall(H.adjoint())) << "the Hermitian gram is exactly Hermitian";

  const ThinSmall S = ThinSmall::Random();
  Eigen::MatrixXcd X = A;
  times_small(X, S);
  EXPECT_LT(relative(X, A * S), 1e-14);
}

TEST(ThinBlock, AnUpperTriangularFactorIsReadAboveTheDiagonalOnly) {
  const Eigen::MatrixXcd A = block(257, 3);
  ThinSmall S = ThinSmall::Random();
  const ThinSmall upper = S.triangularView<Eigen::Upper>();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int i = 0; i < kThinWidth; ++i)
    for (int j = 0; j < i; ++j) S(i, j) = {nan, nan};
  Eigen::MatrixXcd X = A;
  times_small(X, S, true);
  ASSERT_TRUE(X.allFinite());
  EXPECT_LT(relative(X, A * upper), 1e-14);
}

TEST(ThinBlock, BlocksOfAnotherShapeAreRefused) {
  Eigen::MatrixXcd wide = Eigen::MatrixXcd::Zero(10, 5);
  EXPECT_THROW(times_small(wide, ThinSmall::Identity()), InternalError);
  EXPECT_THROW(weighted_gram(block(10, 1), Eigen::VectorXd::Ones(9)), InternalError);
  EXPECT_THROW(weighted_gram(block(10, 1), Eigen::VectorXd::Ones(10), block(11, 2)), InternalError);
}
