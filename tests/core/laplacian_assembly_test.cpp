#include <gtest/gtest.h>

#include <complex>
#include <random>

#include "core/field/face_frames.h"
#include "core/field/laplacian_assembly.h"
#include "core/field/transport.h"
#include "core/mesh/primitives.h"

using namespace bcs;
using C = std::complex<double>;

namespace {
// Same pattern, same order, same bits.
template <class Scalar>
void expect_identical(Eigen::SparseMatrix<Scalar> got, Eigen::SparseMatrix<Scalar> want) {
  got.makeCompressed();
  want.makeCompressed();
  ASSERT_EQ(got.rows(), want.rows());
  ASSERT_EQ(got.cols(), want.cols());
  ASSERT_EQ(got.nonZeros(), want.nonZeros());
  for (Eigen::Index j = 0; j <= got.cols(); ++j) ASSERT_EQ(got.outerIndexPtr()[j], want.outerIndexPtr()[j]);
  for (Eigen::Index p = 0; p < got.nonZeros(); ++p) {
    ASSERT_EQ(got.innerIndexPtr()[p], want.innerIndexPtr()[p]);
    ASSERT_EQ(got.valuePtr()[p], want.valuePtr()[p]) << "entry " << p;  // exact, not near
  }
}
}  // namespace

// Issue 12: the solvers' matrices are built from the adjacency (cheaper than triplets and a
// sparse product), and must be the very matrices the triplets and the product made.
TEST(LaplacianAssembly, TheDirectBuildsEqualTheTripletsAndTheProductBitForBit) {
  for (const char* name : {"torus", "genus2"}) {
    const SurfaceMesh m = SurfaceMesh::from_soup(make_primitive(name, 3000));
    SCOPED_TRACE(name);
    // The vertex rows, as the prescribed solver's triplet list had them.
    std::vector<Eigen::Triplet<double>> tv;
    for (int v = 1; v < m.num_vertices(); ++v)
      for (int h : m.outgoing_halfedges(v)) {
        const int c = SurfaceMesh::prev(h);
        tv.emplace_back(v - 1, m.edge(c), m.edge_halfedge(m.edge(c)) == c ? 1.0 : -1.0);
      }
    Eigen::SparseMatrix<double> Av(m.num_vertices() - 1, m.num_edges());
    Av.setFromTriplets(tv.begin(), tv.end());
    const Eigen::SparseMatrix<double> rows = vertex_constraint_rows(m);
    expect_identical(rows, Av);
    // A A^T, and A W^-1 A^T with weights whose sums depend on their order.
    expect_identical(weighted_outer_product(rows, Eigen::VectorXd()), Eigen::SparseMatrix<double>(Av * Av.transpose()));
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> w(0.1, 3.0);
    Eigen::VectorXd d(m.num_edges());
    for (auto& x : d) x = 1.0 / w(rng);
    expect_identical(weighted_outer_product(rows, d), Eigen::SparseMatrix<double>(Av * d.asDiagonal() * Av.transpose()));

    // The connection Laplacian, as the smoothest solver's triplet list had it.
    const std::vector<double> tr = edge_transport(m, face_frames(m));
    std::vector<C> rho(m.num_edges());
    for (int e = 0; e < m.num_edges(); ++e) rho[e] = std::polar(1.0, 4 * tr[e]);
    Eigen::VectorXd shift(m.num_faces());
    for (auto& x : shift) x = 1e-8 * w(rng);
    std::vector<Eigen::Triplet<C>> t;
    std::vector<double> diag(m.num_faces(), 0.0);
    for (int e = 0; e < m.num_edges(); ++e) {
      const int h = m.edge_halfedge(e), f = SurfaceMesh::face_of(h), g = SurfaceMesh::face_of(m.twin(h));
      diag[f] += 1, diag[g] += 1;
      t.emplace_back(g, f, -rho[e]);
      t.emplace_back(f, g, -std::conj(rho[e]));
    }
    for (int f = 0; f < m.num_faces(); ++f) t.emplace_back(f, f, C(diag[f] + shift[f], 0));
    Eigen::SparseMatrix<C> A(m.num_faces(), m.num_faces());
    A.setFromTriplets(t.begin(), t.end());
    expect_identical(connection_laplacian(m, rho, shift), A);
  }
}

// Repeated entries (two edges between the same pair of faces) are summed in list order, as
// setFromTriplets sums them: two triangles glued along two edges (a degenerate, still closed
// and manifold pillow with a third triangle pair).
TEST(LaplacianAssembly, RepeatedEntriesAreSummedLikeTheTripletList) {
  // A tetrahedron's faces meet pairwise once; the "pillow" of two triangles glued along all
  // three edges meets three times: every off-diagonal entry is a sum of three.
  const SurfaceMesh m = SurfaceMesh::from_gluing({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}, {0, 2, 1}}, {5, 4, 3, 2, 1, 0});
  std::vector<C> rho = {std::polar(1.0, 0.3), std::polar(1.0, 1.1), std::polar(1.0, -0.7)};
  Eigen::VectorXd shift = Eigen::VectorXd::Constant(2, 1e-8);
  std::vector<Eigen::Triplet<C>> t;
  std::vector<double> diag(2, 0.0);
  for (int e = 0; e < m.num_edges(); ++e) {
    const int h = m.edge_halfedge(e), f = SurfaceMesh::face_of(h), g = SurfaceMesh::face_of(m.twin(h));
    diag[f] += 1, diag[g] += 1;
    t.emplace_back(g, f, -rho[e]);
    t.emplace_back(f, g, -std::conj(rho[e]));
  }
  for (int f = 0; f < 2; ++f) t.emplace_back(f, f, C(diag[f] + shift[f], 0));
  Eigen::SparseMatrix<C> A(2, 2);
  A.setFromTriplets(t.begin(), t.end());
  ASSERT_EQ(m.num_edges(), 3);
  expect_identical(connection_laplacian(m, rho, shift), A);
}
