#include "core/field/laplacian_assembly.h"

#include <algorithm>
#include <utility>

#include "core/common/error.h"

namespace bcs {

namespace {

// One column's entries as (row, value) in the order a triplet list gave them: sorted by row
// (stably: repeated rows keep their order) and repeated rows summed in that order, as
// setFromTriplets does. Columns here have a handful of entries.
template <class Scalar>
void finish_column(std::vector<std::pair<int, Scalar>>& col, std::vector<int>& inner, std::vector<Scalar>& values) {
  for (size_t i = 1; i < col.size(); ++i)  // insertion sort: stable
    for (size_t j = i; j > 0 && col[j - 1].first > col[j].first; --j) std::swap(col[j - 1], col[j]);
  for (size_t i = 0; i < col.size();) {
    Scalar sum = col[i].second;
    size_t j = i + 1;
    for (; j < col.size() && col[j].first == col[i].first; ++j) sum = sum + col[j].second;
    inner.push_back(col[i].first);
    values.push_back(sum);
    i = j;
  }
}

template <class Scalar>
Eigen::SparseMatrix<Scalar> compressed(int rows, int cols, const std::vector<int>& outer, const std::vector<int>& inner,
                                       const std::vector<Scalar>& values) {
  Eigen::SparseMatrix<Scalar> M(rows, cols);
  M.resizeNonZeros(static_cast<Eigen::Index>(inner.size()));
  std::copy(outer.begin(), outer.end(), M.outerIndexPtr());
  std::copy(inner.begin(), inner.end(), M.innerIndexPtr());
  std::copy(values.begin(), values.end(), M.valuePtr());
  return M;
}

}  // namespace

Eigen::SparseMatrix<double> vertex_constraint_rows(const SurfaceMesh& mesh) {
  const int nv = mesh.num_vertices(), ne = mesh.num_edges();
  // The triplets in their list order (vertex by vertex, its fan in order), counted per column.
  std::vector<int> count(ne + 1, 0);
  std::vector<std::pair<int, int>> entries;  // (row, halfedge c)
  entries.reserve(mesh.num_halfedges());
  for (int v = 1; v < nv; ++v) {
    const int h0 = mesh.vertex_halfedge(v);
    if (h0 < 0) continue;
    int h = h0, visited = 0;
    do {  // outgoing_halfedges(v), without its vector
      const int c = SurfaceMesh::prev(h);
      entries.emplace_back(v - 1, c);
      ++count[mesh.edge(c) + 1];
      h = mesh.rotate_ccw(h);
      ++visited;
    } while (h >= 0 && h != h0 && visited <= mesh.num_halfedges());
  }
  std::vector<int> start(ne + 1, 0);
  for (int e = 0; e < ne; ++e) start[e + 1] = start[e] + count[e + 1];
  std::vector<std::pair<int, double>> by_column(entries.size());
  std::vector<int> fill(start.begin(), start.end() - 1);
  for (const auto& [row, c] : entries) {
    const int e = mesh.edge(c);
    by_column[fill[e]++] = {row, mesh.edge_halfedge(e) == c ? 1.0 : -1.0};
  }
  std::vector<int> outer(ne + 1, 0), inner;
  std::vector<double> values;
  inner.reserve(entries.size());
  values.reserve(entries.size());
  std::vector<std::pair<int, double>> col;
  for (int e = 0; e < ne; ++e) {
    col.assign(by_column.begin() + start[e], by_column.begin() + start[e + 1]);
    finish_column(col, inner, values);
    outer[e + 1] = static_cast<int>(inner.size());
  }
  return compressed(nv - 1, ne, outer, inner, values);
}

Eigen::SparseMatrix<double> weighted_outer_product(const Eigen::SparseMatrix<double>& A, const Eigen::VectorXd& d) {
  if (!A.isCompressed()) throw InternalError("weighted_outer_product needs a compressed matrix");
  if (d.size() && d.size() != A.cols()) throw InternalError("weighted_outer_product: one weight per column");
  const int n = static_cast<int>(A.rows()), m = static_cast<int>(A.cols());
  // A's rows (its transpose's columns), each in increasing column order.
  const Eigen::SparseMatrix<double, Eigen::RowMajor> rows(A);
  // Column j of the result: for k in row j of A (increasing), for i in column k of A, add
  // (A(i,k) d_k) A(j,k): Eigen's order of terms, so the same sums; then the rows sorted.
  std::vector<double> acc(n, 0.0);
  std::vector<char> seen(n, 0);
  std::vector<int> outer(n + 1, 0), inner, pattern;
  std::vector<double> values;
  const int* Ap = A.outerIndexPtr();
  const int* Ai = A.innerIndexPtr();
  const double* Ax = A.valuePtr();
  for (int j = 0; j < n; ++j) {
    pattern.clear();
    for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator r(rows, j); r; ++r) {
      const int k = static_cast<int>(r.col());
      const double y = r.value();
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
    std::sort(pattern.begin(), pattern.end());
    for (int i : pattern) {
      inner.push_back(i);
      values.push_back(acc[i]);
      seen[i] = 0;
    }
    outer[j + 1] = static_cast<int>(inner.size());
  }
  (void)m;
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
  std::vector<int> outer(nf + 1, 0), inner;
  std::vector<C> values;
  inner.reserve(4 * static_cast<size_t>(nf));
  values.reserve(4 * static_cast<size_t>(nf));
  std::vector<std::pair<long long, std::pair<int, C>>> listed;
  std::vector<std::pair<int, C>> col;
  for (int f = 0; f < nf; ++f) {
    listed.clear();
    for (int k = 0; k < 3; ++k) {
      const int x = SurfaceMesh::halfedge(f, k), y = mesh.twin(x);
      if (y < 0) continue;
      const int e = mesh.edge(x), r = SurfaceMesh::face_of(y);
      if (mesh.edge_halfedge(e) == x) listed.push_back({2LL * e, {r, -rho[e]}});
      else listed.push_back({2LL * e + 1, {r, -std::conj(rho[e])}});
    }
    listed.push_back({2LL * ne + f, {f, C(diag[f] + diagonal_shift[f], 0)}});
    std::sort(listed.begin(), listed.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    col.clear();
    for (const auto& entry : listed) col.push_back(entry.second);
    finish_column(col, inner, values);
    outer[f + 1] = static_cast<int>(inner.size());
  }
  return compressed(nf, nf, outer, inner, values);
}

}  // namespace bcs
