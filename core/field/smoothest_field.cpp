#include "core/field/smoothest_field.h"

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
#include <cmath>
#include <complex>

#include "core/common/error.h"
#include "core/mesh/geometry.h"

namespace bcs {

RosyField smoothest_field(const SurfaceMesh& mesh, const FaceFrames& frames, const std::vector<double>& transport,
                          int N, SmoothestFieldStats* stats) {
  check_rosy_n(N);
  using C = std::complex<double>;
  const int nf = mesh.num_faces();
  std::vector<double> area(nf);
  double total = 0;
  for (int f = 0; f < nf; ++f) total += area[f] = face_area(mesh, f);
  for (auto& a : area) a *= nf / total;  // mean 1: keeps the shift well scaled

  std::vector<Eigen::Triplet<C>> t;
  t.reserve(4 * mesh.num_edges());
  std::vector<double> diag(nf, 0.0);
  for (int e = 0; e < mesh.num_edges(); ++e) {
    const int h = mesh.edge_halfedge(e), tw = mesh.twin(h);
    if (tw < 0) continue;
    const int f = SurfaceMesh::face_of(h), g = SurfaceMesh::face_of(tw);
    const C rho = std::polar(1.0, N * transport[e]);  // carries z_f into g's frame
    diag[f] += 1;
    diag[g] += 1;
    t.emplace_back(g, f, -rho);
    t.emplace_back(f, g, -std::conj(rho));
  }
  const double shift = 1e-8;
  for (int f = 0; f < nf; ++f) t.emplace_back(f, f, C(diag[f] + shift * area[f], 0));
  Eigen::SparseMatrix<C> A(nf, nf);
  A.setFromTriplets(t.begin(), t.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<C>> solver(A);
  if (solver.info() != Eigen::Success) throw InternalError("connection Laplacian factorisation failed");

  // Plain inverse iteration converges like lambda1/lambda2, close to 1 on surfaces with
  // near-degenerate optima (tori, symmetric shapes). Subspace iteration on a block of vectors
  // with a Rayleigh-Ritz step converges like lambda1/lambda(b+1) instead.
  constexpr int b = 4;
  Eigen::MatrixXcd X(nf, b);
  for (int j = 0; j < b; ++j)
    for (int f = 0; f < nf; ++f) X(f, j) = std::polar(1.0, 0.37 * f * (j + 1) + 0.11 * j);
  const Eigen::VectorXd sqrt_area = Eigen::Map<const Eigen::VectorXd>(area.data(), nf).cwiseSqrt();
  int it = 0;
  double lambda = 0, prev = -1;
  for (; it < 25; ++it) {
    Eigen::MatrixXcd MX = Eigen::Map<const Eigen::VectorXd>(area.data(), nf).asDiagonal() * X;
    X = solver.solve(MX);
    // M-orthonormalise (QR of M^1/2 X), then Rayleigh-Ritz in the block.
    Eigen::MatrixXcd Y = sqrt_area.asDiagonal() * X;
    Eigen::HouseholderQR<Eigen::MatrixXcd> qr(Y);
    Y = qr.householderQ() * Eigen::MatrixXcd::Identity(nf, b);
    X = sqrt_area.cwiseInverse().asDiagonal() * Y;
    const Eigen::MatrixXcd AX = A * X;
    const Eigen::MatrixXcd small = X.adjoint() * AX;
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd> es(0.5 * (small + small.adjoint()));
    X = X * es.eigenvectors();
    lambda = es.eigenvalues()[0] - shift;
    if (prev >= 0 && std::abs(prev - lambda) <= 1e-4 * std::abs(lambda)) break;  // energy stable to 1e-4
    prev = lambda;
  }
  const Eigen::VectorXcd x = X.col(0);
  if (stats) *stats = {it + 1, lambda};
  RosyField field{N, std::vector<double>(nf)};
  for (int f = 0; f < nf; ++f) field.angle[f] = std::arg(x[f]) / N;
  (void)frames;
  return field;
}

}  // namespace bcs
