#include "core/field/smoothest_field.h"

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

  Eigen::VectorXcd x(nf);
  for (int f = 0; f < nf; ++f) x[f] = std::polar(1.0, 0.37 * f);  // deterministic start
  auto mnorm = [&](const Eigen::VectorXcd& v) {
    double s = 0;
    for (int f = 0; f < nf; ++f) s += area[f] * std::norm(v[f]);
    return std::sqrt(s);
  };
  x /= mnorm(x);
  int it = 0;
  double lambda = 0, prev = -1;
  for (; it < 200; ++it) {
    Eigen::VectorXcd mx(nf);
    for (int f = 0; f < nf; ++f) mx[f] = area[f] * x[f];
    x = solver.solve(mx);
    x /= mnorm(x);
    lambda = (x.adjoint() * (A * x))(0).real() - shift;
    if (prev >= 0 && std::abs(prev - lambda) <= 1e-10 * std::max(1.0, std::abs(lambda))) break;
    prev = lambda;
  }
  if (stats) *stats = {it + 1, lambda};
  RosyField field{N, std::vector<double>(nf)};
  for (int f = 0; f < nf; ++f) field.angle[f] = std::arg(x[f]) / N;
  (void)frames;
  return field;
}

}  // namespace bcs
