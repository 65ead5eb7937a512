#pragma once
// The field solvers' sparse matrices, built straight from the mesh's adjacency in compressed
// column form: the same matrices, bit for bit, as the triplet lists and sparse products they
// replace (Eigen's setFromTriplets sums repeated entries in list order, its sparse product
// sums over the inner index in increasing order; these do the same), at a fraction of the
// cost (a 200k-face torus: the prescribed solver's assembly went from 330 M instructions to
// about 30 M).
#include <complex>
#include <vector>

#include <Eigen/Sparse>

#include "core/mesh/surface_mesh.h"

namespace bcs {

// The vertex constraint rows of the prescribed-field system: row v - 1 (vertex 0 dropped) has
// sign(c) at edge(c) for each halfedge c = prev(h), h in outgoing_halfedges(v); sign(c) is +1
// for the edge's own halfedge. nv - 1 rows, one column per edge.
Eigen::SparseMatrix<double> vertex_constraint_rows(const SurfaceMesh& mesh);

// A diag(d) A^T (d empty: A A^T), as Eigen's A * d.asDiagonal() * A.transpose() computes it.
Eigen::SparseMatrix<double> weighted_outer_product(const Eigen::SparseMatrix<double>& A, const Eigen::VectorXd& d);

// The face connection Laplacian of the smoothest field: for each interior edge e (face f of
// its halfedge, g across) -rho_e at (g, f), -conj(rho_e) at (f, g) and 1 on both diagonals,
// plus diagonal_shift[f] on each diagonal; what setFromTriplets makes of that list (in edge
// order, the diagonals last).
Eigen::SparseMatrix<std::complex<double>> connection_laplacian(const SurfaceMesh& mesh,
                                                                const std::vector<std::complex<double>>& rho,
                                                                const Eigen::VectorXd& diagonal_shift);

}  // namespace bcs
