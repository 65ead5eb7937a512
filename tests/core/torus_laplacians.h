#pragma once
// The two matrices a staged edit factorises, on a torus, for the sparse solver's tests: the face
// connection Laplacian (Hermitian positive definite with the shift) and the vertex graph
// Laplacian with vertex 0 dropped (the prescribed field's Av Av^T pattern, positive definite).
#include <complex>
#include <vector>

#include <Eigen/Sparse>

#include "core/field/face_frames.h"
#include "core/field/transport.h"
#include "core/mesh/primitives.h"

namespace bcs {

using C = std::complex<double>;

inline Eigen::SparseMatrix<C> connection_laplacian(int faces, int N) {
  const SurfaceMesh m = SurfaceMesh::from_soup(make_primitive("torus", faces));
  const std::vector<double> tr = edge_transport(m, face_frames(m));
  std::vector<Eigen::Triplet<C>> t;
  std::vector<double> diag(m.num_faces(), 0.0);
  for (int e = 0; e < m.num_edges(); ++e) {
    const int h = m.edge_halfedge(e), f = SurfaceMesh::face_of(h), g = SurfaceMesh::face_of(m.twin(h));
    const C rho = std::polar(1.0, N * tr[e]);
    diag[f] += 1, diag[g] += 1;
    t.emplace_back(g, f, -rho);
    t.emplace_back(f, g, -std::conj(rho));
  }
  for (int f = 0; f < m.num_faces(); ++f) t.emplace_back(f, f, C(diag[f] + 1e-6, 0));
  Eigen::SparseMatrix<C> A(m.num_faces(), m.num_faces());
  A.setFromTriplets(t.begin(), t.end());
  return A;
}

inline Eigen::SparseMatrix<double> surface_laplacian(int faces) {
  const SurfaceMesh m = SurfaceMesh::from_soup(make_primitive("torus", faces));
  std::vector<Eigen::Triplet<double>> t;
  std::vector<double> diag(m.num_vertices(), 0.0);
  for (int e = 0; e < m.num_edges(); ++e) {
    const int h = m.edge_halfedge(e), a = m.tail(h), b = m.head(h);
    diag[a] += 1, diag[b] += 1;
    if (a > 0 && b > 0) t.emplace_back(a - 1, b - 1, -1.0), t.emplace_back(b - 1, a - 1, -1.0);
  }
  for (int v = 1; v < m.num_vertices(); ++v) t.emplace_back(v - 1, v - 1, diag[v]);
  Eigen::SparseMatrix<double> A(m.num_vertices() - 1, m.num_vertices() - 1);
  A.setFromTriplets(t.begin(), t.end());
  return A;
}

}  // namespace bcs
