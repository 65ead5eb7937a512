#include <gtest/gtest.h>

#include <algorithm>
#include <climits>
#include <limits>
#include <vector>

#include <Eigen/SparseCholesky>

#include "core/linalg/stepped_ldlt.h"
#include "core/linalg/stepped_ordering.h"
#include "tests/core/torus_laplacians.h"

using namespace bcs;

namespace {
// Small pieces, so the dissection runs at test sizes.
OrderingOptions dissect(int piece_size) {
  OrderingOptions o;
  o.dissect_above = 0;
  o.piece_size = piece_size;
  return o;
}

OrderingOptions plain_amd() {
  OrderingOptions o;
  o.dissect_above = INT_MAX;
  return o;
}

template <class Scalar>
SteppedOrdering::Permutation ordering_in_steps(const Eigen::SparseMatrix<Scalar>& A, OrderingOptions o, double budget,
                                               int* units = nullptr) {
  SteppedOrdering s(A, o);
  double last = s.progress();
  int count = 0;
  for (; !s.step(budget); ++count) {
    EXPECT_GE(s.progress(), last);
    last = s.progress();
  }
  if (units) *units = count + 1;
  return s.order();
}

bool is_permutation(const SteppedOrdering::Permutation& p, int n) {
  std::vector<int> seen(n, 0);
  if (p.indices().size() != n) return false;
  for (int k = 0; k < n; ++k)
    if (p.indices()[k] < 0 || p.indices()[k] >= n || seen[p.indices()[k]]++) return false;
  return true;
}

template <class Scalar>
long long fill(const Eigen::SparseMatrix<Scalar>& A, OrderingOptions o) {
  SteppedLDLT<Scalar> s(A, o);
  s.factorise();
  return s.nonzeros();
}
}  // namespace

TEST(SteppedOrdering, TheOrderIsAPermutationThatDoesNotDependOnTheBudget) {
  const Eigen::SparseMatrix<C> A = connection_laplacian(20000, 4);
  int units = 0;
  const SteppedOrdering::Permutation one_unit_each = ordering_in_steps(A, dissect(2000), 0.0, &units);
  EXPECT_TRUE(is_permutation(one_unit_each, static_cast<int>(A.rows())));
  // Cuts, then an AMD call per piece and per separator, then the assembly.
  EXPECT_GT(units, 2 * (20000 / 2000));
  const SteppedOrdering::Permutation at_once = ordering_in_steps(A, dissect(2000), 1e9);
  EXPECT_EQ(one_unit_each.indices(), at_once.indices());
  SteppedOrdering s(A, dissect(2000));
  while (!s.step(0.0)) {
  }
  EXPECT_GE(s.pieces(), 20000 / 2000);
  EXPECT_GT(s.separator_size(), 0);
  EXPECT_LT(s.separator_size(), 20000 / 10);  // small separators, not thick level bands
}

TEST(SteppedOrdering, DissectedFactorsSolveLikeEigensAndFillLittleMoreThanAMD) {
  // Both matrices a staged edit factorises, dissected into pieces far smaller than the
  // defaults' (so more fill than at 200k faces with 20k-vertex pieces, where bench/README.md
  // has the figures): the solves still agree with Eigen's to rounding.
  const Eigen::SparseMatrix<C> A = connection_laplacian(20000, 4);
  const Eigen::MatrixXcd b = Eigen::MatrixXcd::Random(A.rows(), 4);
  const Eigen::MatrixXcd want = Eigen::SimplicialLDLT<Eigen::SparseMatrix<C>>(A).solve(b);
  SteppedLDLT<C> whole(A, dissect(5000));
  whole.factorise();
  const Eigen::MatrixXcd got = whole.solve(b);
  EXPECT_LT((got - want).norm() / want.norm(), 1e-9);
  EXPECT_LT((A * got - b).norm() / b.norm(), 1e-9);
  EXPECT_LT(static_cast<double>(whole.nonzeros()), 1.15 * static_cast<double>(fill(A, plain_amd())));

  // In the smallest steps: the same factor bit for bit, progress never going back.
  SteppedLDLT<C> stepped(A, dissect(5000));
  int ordering_units = 0;
  double last = 0;
  while (stepped.progress() < 0.05) {
    EXPECT_FALSE(stepped.step(0.0));
    EXPECT_GE(stepped.progress(), last);
    last = stepped.progress();
    ++ordering_units;
  }
  EXPECT_GT(ordering_units, 4);
  while (!stepped.step(0.0)) {
    EXPECT_GE(stepped.progress(), last);
    last = stepped.progress();
  }
  EXPECT_EQ(stepped.solve(b), got);

  const Eigen::SparseMatrix<double> L = surface_laplacian(20000);
  const Eigen::VectorXd r = Eigen::VectorXd::Random(L.rows());
  SteppedLDLT<double> real(L, dissect(3000));
  real.factorise();
  EXPECT_LT((L * real.solve(r) - r).norm() / r.norm(), 1e-9);
  EXPECT_LT(static_cast<double>(real.nonzeros()), 1.15 * static_cast<double>(fill(L, plain_amd())));
}

TEST(SteppedOrdering, BelowTheThresholdTheFactorIsPlainAMDs) {
  const Eigen::SparseMatrix<C> A = connection_laplacian(4000, 4);
  ASSERT_LE(A.rows(), OrderingOptions{}.dissect_above);
  const Eigen::MatrixXcd b = Eigen::MatrixXcd::Random(A.rows(), 2);
  SteppedLDLT<C> by_default(A), amd(A, plain_amd());
  by_default.factorise();
  amd.factorise();
  EXPECT_EQ(by_default.solve(b), amd.solve(b));
}

TEST(SteppedOrdering, ComponentsAndGraphsWithoutAGoodCut) {
  // Two tori side by side (two components), and an arrow matrix (a star: no cut separates
  // it): each ordered, and factorised correctly.
  const Eigen::SparseMatrix<C> T = connection_laplacian(3000, 4);
  const int t = static_cast<int>(T.rows());
  std::vector<Eigen::Triplet<C>> two;
  for (int k = 0; k < t; ++k)
    for (Eigen::SparseMatrix<C>::InnerIterator it(T, k); it; ++it) {
      two.emplace_back(static_cast<int>(it.row()), k, it.value());
      two.emplace_back(static_cast<int>(it.row()) + t, k + t, it.value());
    }
  Eigen::SparseMatrix<C> A(2 * t, 2 * t);
  A.setFromTriplets(two.begin(), two.end());
  const int n = 600;
  std::vector<Eigen::Triplet<double>> star;
  for (int i = 1; i < n; ++i) star.emplace_back(i, 0, -1.0), star.emplace_back(0, i, -1.0), star.emplace_back(i, i, 2.0);
  star.emplace_back(0, 0, 2.0 * n);
  Eigen::SparseMatrix<double> S(n, n);
  S.setFromTriplets(star.begin(), star.end());

  const Eigen::VectorXcd b = Eigen::VectorXcd::Random(2 * t);
  SteppedLDLT<C> a(A, dissect(500));
  a.factorise();
  EXPECT_LT((A * a.solve(b) - b).norm() / b.norm(), 1e-9);
  SteppedOrdering components(A, dissect(500));
  while (!components.step(0.0)) {
  }
  EXPECT_GE(components.pieces(), 2);
  const Eigen::VectorXd c = Eigen::VectorXd::Random(n);
  SteppedLDLT<double> s(S, dissect(50));
  s.factorise();
  EXPECT_LT((S * s.solve(c) - c).norm() / c.norm(), 1e-10);
  EXPECT_EQ(s.nonzeros(), n - 1);  // the hub last: no fill
}
