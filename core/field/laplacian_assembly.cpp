#include "core/field/laplacian_assembly.h"

#include <algorithm>
#include <utility>

#include "core/common/error.h"

namespace bcs {

namespace {

// A compressed matrix from its arrays (outer of size cols + 1).
template <class Scalar>
Eigen::SparseMatrix<Scalar> compressed(int rows, int cols, const std::vector<int>& outer, const std::vector<int>& inner,
                                       const std::vector<Scalar>& values) {
  Eigen::SparseMatrix<Scalar> M(rows, cols);
  M.resizeNonZeros(static_cast<Eigen::Index>(outer[cols]));
  std::copy(outer.begin(), outer.end(), M.outerIndexPtr());
  std::copy(inner.begin(), inner.begin() + outer[cols], M.innerIndexPtr());
  std::copy(values.begin(), values.begin() + outer[cols], M.valuePtr());
  return M;
}

}  // namespace

Eigen::SparseMatrix<double> vertex_constraint_rows(const SurfaceMesh& mesh) {
  const int nv = mesh.num_vertices(), ne = mesh.num_edges();
  // The triplet list's order: vertex by vertex, its fan in order (outgoing_halfedges, without
  // its vector). Walked twice: to count the entries of each column, then to place them.
  const auto for_each_entry = [&](auto&& visit) {
    for (int v = 1; v < nv; ++v) {
      const int h0 = mesh.vertex_halfedge(v);
      if (h0 < 0) continue;
      int h = h0, visited = 0;
      do {
        visit(v - 1, SurfaceMesh::prev(h));
        h = mesh.rotate_ccw(h);
        ++visited;
      } while (h >= 0 && h != h0 && visited <= mesh.num_halfedges());
    }
  };
  std::vector<int> outer(ne + 1, 0);
  for_each_entry([&](int, int c) { ++outer[mesh.edge(c) + 1]; });
  for (int e = 0; e < ne; ++e) outer[e + 1] += outer[e];
  std::vector<int> inner(outer[ne]), fill(outer.begin(), outer.end() - 1);
  std::vector<double> values(outer[ne]);
  for_each_entry([&](int row, int c) {
    const int e = mesh.edge(c), p = fill[e]++;
    inner[p] = row;
    values[p] = mesh.edge_halfedge(e) == c ? 1.0 : -1.0;
  });
  // Rows arrive in increasing order, so each column is sorted; a row twice in a column (not on
  // a manifold mesh) is summed in list order, as setFromTriplets does.
  int out = 0;
  for (int e = 0, p = 0; e < ne; ++e) {
    const int end = outer[e + 1];
    outer[e] = out;
    for (; p < end; ++p) {
      if (out > outer[e] && inner[out - 1] == inner[p]) values[out - 1] = values[out - 1] + values[p];
      else inner[out] = inner[p], values[out] = values[p], ++out;
    }
  }
  outer[ne] = out;
  return compressed(nv - 1, ne, outer, inner, values);
}

Eigen::SparseMatrix<double> weighted_outer_product(const Eigen::SparseMatrix<double>& A, const Eigen::VectorXd& d) {
  if (!A.isCompressed()) throw InternalError("weighted_outer_product needs a compressed matrix");
  if (d.size() && d.size() != A.cols()) throw InternalError("weighted_outer_product: one weight per column");
  const int n = static_cast<int>(A.rows()), m = static_cast<int>(A.cols());
  const int* Ap = A.outerIndexPtr();
  const int* Ai = A.innerIndexPtr();
  const double* Ax = A.valuePtr();
  // A's rows (its transpose's columns) by a counting sort: each in increasing column order.
  std::vector<int> Rp(n + 1, 0), Rj(Ap[m]);
  std::vector<double> Rx(Ap[m]);
  for (int p = 0; p < Ap[m]; ++p) ++Rp[Ai[p] + 1];
  for (int i = 0; i < n; ++i) Rp[i + 1] += Rp[i];
  {
    std::vector<int> fill(Rp.begin(), Rp.end() - 1);
    for (int k = 0; k < m; ++k)
      for (int p = Ap[k]; p < Ap[k + 1]; ++p) {
        const int q = fill[Ai[p]]++;
        Rj[q] = k;
        Rx[q] = Ax[p];
      }
  }
  // Column j of the result: for k in row j of A (increasing), for i in column k of A, add
  // (A(i,k) d_k) A(j,k): Eigen's order of terms, so the same sums; then the rows sorted.
  std::vector<double> acc(n, 0.0);
  std::vector<char> seen(n, 0);
  std::vector<int> outer(n + 1, 0), inner, pattern;
  std::vector<double> values;
  inner.reserve(static_cast<size_t>(n) * 8);
  values.reserve(static_cast<size_t>(n) * 8);
  for (int j = 0; j < n; ++j) {
    pattern.clear();
    for (int r = Rp[j]; r < Rp[j + 1]; ++r) {
      const int k = Rj[r];
      const double y = Rx[r];
      for (int p = Ap[k]; p < Ap[k + 1]; ++p) {
        const int i = Ai[p];
        const double x = d.size() ? Ax[p] * d[k] : Ax[p];
        if (!seen[i]) {
          seen[i] = 1;
          acc[i] = x * y;
          pattern.push_back(i);
        } else {
          acc[i] += x * y;
        }
      }
    }
    for (size_t a = 1; a < pattern.size(); ++a)  // a handful of rows: insertion sort
      for (size_t b = a; b > 0 && pattern[b - 1] > pattern[b]; --b) std::swap(pattern[b - 1], pattern[b]);
    for (int i : pattern) {
      inner.push_back(i);
      values.push_back(acc[i]);
      seen[i] = 0;
    }
    outer[j + 1] = static_cast<int>(inner.size());
  }
  return compressed(n, n, outer, inner, values);
}

Eigen::SparseMatrix<std::complex<double>> connection_laplacian(const SurfaceMesh& mesh,
                                                                const std::vector<std::complex<double>>& rho,
                                                                const Eigen::VectorXd& diagonal_shift) {
  using C = std::complex<double>;
  const int nf = mesh.num_faces(), ne = mesh.num_edges();
  if (static_cast<int>(rho.size()) != ne || diagonal_shift.size() != nf)
    throw InternalError("connection_laplacian: one rotation per edge and one shift per face");
  // The diagonal's count of interior edges, summed as the triplet list's loop did (in edge order).
  std::vector<double> diag(nf, 0.0);
  for (int e = 0; e < ne; ++e) {
    const int h = mesh.edge_halfedge(e), tw = mesh.twin(h);
    if (tw < 0) continue;
    diag[SurfaceMesh::face_of(h)] += 1;
    diag[SurfaceMesh::face_of(tw)] += 1;
  }
  // Column f: for each halfedge x of f with a twin y (in face r), the triplet of x's edge
  // that lands in column f: (r, f, -rho) when x is the edge's own halfedge, else
  // (r, f, -conj(rho)); list position 2e or 2e + 1; then the diagonal, last in the list.
  // Sorted by (row, list position), repeated rows summed in list order: setFromTriplets.
  struct Entry {
    int row;
    long long listed;
    C value;
  };
  // Written straight into the matrix (at most 4 entries a column): fresh pages are a good part
  // of the cost, so nothing is staged and copied.
  Eigen::SparseMatrix<C> M(nf, nf);
  M.resizeNonZeros(4 * static_cast<Eigen::Index>(nf));
  int* outer = M.outerIndexPtr();
  int* inner = M.innerIndexPtr();
  C* values = M.valuePtr();
  outer[0] = 0;
  int out = 0;
  for (int f = 0; f < nf; ++f) {
    Entry col[4];
    int len = 0;
    for (int k = 0; k < 3; ++k) {
      const int x = SurfaceMesh::halfedge(f, k), y = mesh.twin(x);
      if (y < 0) continue;
      const int e = mesh.edge(x), r = SurfaceMesh::face_of(y);
      if (mesh.edge_halfedge(e) == x) col[len++] = {r, 2LL * e, -rho[e]};
      else col[len++] = {r, 2LL * e + 1, -std::conj(rho[e])};
    }
    col[len++] = {f, 2LL * ne + f, C(diag[f] + diagonal_shift[f], 0)};
    for (int a = 1; a < len; ++a)
      for (int b = a; b > 0 && (col[b - 1].row > col[b].row || (col[b - 1].row == col[b].row && col[b - 1].listed > col[b].listed)); --b)
        std::swap(col[b - 1], col[b]);
    for (int a = 0; a < len; ++a) {
      if (out > outer[f] && inner[out - 1] == col[a].row) values[out - 1] = values[out - 1] + col[a].value;
      else inner[out] = col[a].row, values[out] = col[a].value, ++out;
    }
    outer[f + 1] = out;
  }
  M.data().resize(out);  // keeps the allocation
  return M;
}

}  // namespace bcs
