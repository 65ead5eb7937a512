#include <gtest/gtest.h>

#include <complex>
#include <random>

#include <Eigen/SparseCholesky>

#include "core/common/error.h"
#include "core/linalg/stepped_ldlt.h"
#include "tests/core/torus_laplacians.h"

using namespace bcs;


TEST(SteppedLDLT, ComplexSolvesMatchEigenWhateverTheSteps) {
  const Eigen::SparseMatrix<C> A = connection_laplacian(20000, 4);
  Eigen::MatrixXcd b = Eigen::MatrixXcd::Random(A.rows(), 3);
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<C>> ref(A);
  const Eigen::MatrixXcd want = ref.solve(b);

  SteppedLDLT<C> whole(A);
  whole.factorise();
  const Eigen::MatrixXcd got = whole.solve(b);
  EXPECT_LT((got - want).norm() / want.norm(), 1e-9);
  EXPECT_LT((A * got - b).norm() / b.norm(), 1e-9);

  SteppedLDLT<C> stepped(A);
  EXPECT_THROW(stepped.solve(b), InternalError);
  // The smallest steps run one unit each: the ordering, then the analysis in several units
  // (P A P^T, the elimination tree and column counts, L's arrays), then blocks of rows. A page
  // shows progress between them.
  EXPECT_FALSE(stepped.step(0.0));
  EXPECT_EQ(stepped.nonzeros(), 0);  // ordered, not analysed
  EXPECT_DOUBLE_EQ(stepped.progress(), 0.05);
  int analysis_units = 0;
  double last = stepped.progress();
  while (stepped.nonzeros() == 0) {
    EXPECT_FALSE(stepped.step(0.0));
    EXPECT_GE(stepped.progress(), last);
    last = stepped.progress();
    ++analysis_units;
  }
  EXPECT_GE(analysis_units, 8);  // its stages take several units each at this size
  EXPECT_EQ(stepped.nonzeros(), whole.nonzeros());
  EXPECT_DOUBLE_EQ(stepped.progress(), 0.1);  // analysed, no row of L yet
  int steps = 0;
  while (!stepped.step(0.0)) {  // one block of rows each
    EXPECT_GE(stepped.progress(), last);
    last = stepped.progress();
    ++steps;
  }
  EXPECT_GT(steps, 3);
  EXPECT_EQ(stepped.solve(b), got);  // bit for bit: the split does not change the arithmetic
  EXPECT_EQ(stepped.nonzeros(), whole.nonzeros());
  // The stepped P A P^T is Eigen's, entry for entry: refactorise() builds Eigen's and refuses
  // another pattern, and the same values in the same places give the same factor.
  stepped.refactorise(A);
  EXPECT_EQ(stepped.solve(b), got);
}

TEST(SteppedLDLT, RealSolveAndARefusedIndefiniteMatrix) {
  std::mt19937 rng(3);
  const int n = 300;
  std::vector<Eigen::Triplet<double>> t;
  std::uniform_int_distribution<int> pick(0, n - 1);
  std::vector<double> diag(n, 1.0);
  for (int i = 0; i < 3 * n; ++i) {
    const int a = pick(rng), b = pick(rng);
    if (a == b) continue;
    t.emplace_back(a, b, -1.0), t.emplace_back(b, a, -1.0);
    diag[a] += 1, diag[b] += 1;
  }
  for (int i = 0; i < n; ++i) t.emplace_back(i, i, diag[i]);
  Eigen::SparseMatrix<double> A(n, n);
  A.setFromTriplets(t.begin(), t.end());
  const Eigen::VectorXd b = Eigen::VectorXd::Random(n);
  SteppedLDLT<double> s(A);
  s.factorise();
  EXPECT_LT((A * s.solve(b) - b).norm() / b.norm(), 1e-10);

  A.coeffRef(7, 7) = -5;  // no longer positive definite
  SteppedLDLT<double> bad(A);
  EXPECT_THROW(bad.factorise(), InternalError);
}

TEST(SteppedLDLT, RefactorisingNewValuesMatchesAFreshFactorisation) {
  const Eigen::SparseMatrix<C> A = connection_laplacian(1000, 4);
  Eigen::SparseMatrix<C> B = A;  // same pattern, other values (still Hermitian positive definite)
  for (int k = 0; k < B.outerSize(); ++k)
    for (Eigen::SparseMatrix<C>::InnerIterator it(B, k); it; ++it)
      if (it.row() == it.col()) it.valueRef() *= 3.0;
  const Eigen::MatrixXcd b = Eigen::MatrixXcd::Random(A.rows(), 2);
  SteppedLDLT<C> s(A);
  s.factorise();
  s.refactorise(B);
  SteppedLDLT<C> fresh(B);
  fresh.factorise();
  EXPECT_EQ(s.solve(b), fresh.solve(b));  // the same ordering, so the same arithmetic
  EXPECT_LT((B * s.solve(b) - b).norm() / b.norm(), 1e-9);
  Eigen::SparseMatrix<C> other = connection_laplacian(1000, 4);
  other.coeffRef(0, A.rows() - 1) = C(-1e-3, 0), other.coeffRef(A.rows() - 1, 0) = C(-1e-3, 0);
  EXPECT_THROW(s.refactorise(other), InternalError);
}

// Issue 12 (no step blocks the page long): a solve run in pieces, one block of rows per
// piece at the smallest budget, gives solve()'s numbers bit for bit, for any width (the
// fixed widths and the general one) and any budget.
TEST(SteppedLDLT, ASolveInPiecesEqualsTheWholeSolveBitForBit) {
  const Eigen::SparseMatrix<C> A = connection_laplacian(3000, 4);
  SteppedLDLT<C> ldlt(A);
  ldlt.factorise();
  for (int width : {1, 3, 4}) {
    const Eigen::MatrixXcd b = Eigen::MatrixXcd::Random(A.rows(), width);
    const Eigen::MatrixXcd want = ldlt.solve(b);
    for (double budget : {0.0, 0.05, std::numeric_limits<double>::infinity()}) {
      SteppedLDLT<C>::SteppedSolve s = ldlt.start_solve(b);
      EXPECT_THROW(s.result(), InternalError);
      EXPECT_EQ(s.progress(), 0.0);
      int pieces = 0;
      double last = 0;
      while (!s.step(budget)) {
        EXPECT_GT(s.progress(), last) << "every piece moves the solve on";
        EXPECT_LT(s.progress(), 1.0);
        last = s.progress();
        ++pieces;
      }
      EXPECT_EQ(s.progress(), 1.0);
      if (budget == 0.0) EXPECT_GT(pieces, 6) << "the three passes, each in several blocks";
      EXPECT_EQ(s.result(), want) << "width " << width << ", budget " << budget;
      Eigen::MatrixXcd into = Eigen::MatrixXcd::Ones(A.rows(), width);
      s.result(into);
      EXPECT_EQ(into, want);
    }
  }
  EXPECT_THROW(ldlt.start_solve(Eigen::MatrixXcd::Zero(A.rows() + 1, 4)), InternalError);
  SteppedLDLT<C> unfactorised(A);
  EXPECT_THROW(unfactorised.start_solve(Eigen::MatrixXcd::Zero(A.rows(), 4)), InternalError);
}

TEST(SteppedLDLT, ARealSolveInPiecesEqualsTheWholeSolve) {
  // The surface Laplacian's kind: a grid graph Laplacian plus a small shift.
  const int side = 60, n = side * side;
  std::vector<Eigen::Triplet<double>> t;
  for (int i = 0; i < side; ++i)
    for (int j = 0; j < side; ++j) {
      const int v = i * side + j;
      t.emplace_back(v, v, 4.01);
      if (j + 1 < side) t.emplace_back(v, v + 1, -1.0), t.emplace_back(v + 1, v, -1.0);
      if (i + 1 < side) t.emplace_back(v, v + side, -1.0), t.emplace_back(v + side, v, -1.0);
    }
  Eigen::SparseMatrix<double> A(n, n);
  A.setFromTriplets(t.begin(), t.end());
  SteppedLDLT<double> ldlt(A);
  ldlt.factorise();
  const Eigen::MatrixXd b = Eigen::MatrixXd::Random(n, 2);
  SteppedLDLT<double>::SteppedSolve s = ldlt.start_solve(b);
  while (!s.step(0.0)) {
  }
  EXPECT_EQ(s.result(), ldlt.solve(b));
  EXPECT_LT((A * s.result() - b).norm() / b.norm(), 1e-12);
}
