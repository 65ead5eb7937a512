#include "core/realize/cotan_laplacian.h"

#include <string>

#include "core/common/error.h"

namespace bcs {

std::vector<double> halfedge_cotangents(const SurfaceMesh& mesh) {
  std::vector<double> cot(mesh.num_halfedges());
  for (int f = 0; f < mesh.num_faces(); ++f) {
    const auto& t = mesh.triangle(f);
    for (int i = 0; i < 3; ++i) {
      const Vec3& o = mesh.position(t[(i + 2) % 3]);
      const Vec3 u = mesh.position(t[i]) - o, v = mesh.position(t[(i + 1) % 3]) - o;
      const double twice_area = u.cross(v).norm();
      if (!(twice_area > 0))
        throw MeshError("face " + std::to_string(f) + " has zero area: remove degenerate faces (bcs info --remove-degenerate)");
      cot[3 * f + i] = u.dot(v) / twice_area;
    }
  }
  return cot;
}

namespace {
// The triplets (a, b, -w) and (b, a, -w) per halfedge a -> b, then the diagonal, through
// setFromTriplets (which sums an entry's terms in triplet order): the definition, used as
// it is where two edges join the same two vertices.
Eigen::SparseMatrix<double> laplacian_of_triplets(const SurfaceMesh& mesh, const std::vector<double>& cot,
                                                  const std::vector<double>& diagonal) {
  const int n = mesh.num_vertices();
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(2 * cot.size() + n);
  for (int h = 0; h < mesh.num_halfedges(); ++h) {
    const int a = mesh.tail(h), b = mesh.head(h);
    const double w = 0.5 * cot[h];
    entries.emplace_back(a, b, -w);
    entries.emplace_back(b, a, -w);
  }
  for (int v = 0; v < n; ++v) entries.emplace_back(v, v, diagonal[v]);
  Eigen::SparseMatrix<double> K(n, n);
  K.setFromTriplets(entries.begin(), entries.end());  // sums duplicates, keeps zero weights (the pattern stays the graph)
  return K;
}
}  // namespace

Eigen::SparseMatrix<double> cotan_laplacian(const SurfaceMesh& mesh, const std::vector<double>& cot) {
  const int n = mesh.num_vertices(), nh = mesh.num_halfedges();
  std::vector<double> diagonal(n, 0.0);
  for (int h = 0; h < nh; ++h) {
    const double w = 0.5 * cot[h];
    diagonal[mesh.tail(h)] += w;
    diagonal[mesh.head(h)] += w;
  }
  // The same matrix bit for bit, written straight into its compressed columns: each edge's
  // entry (its halfedges' terms summed in halfedge order, as setFromTriplets sums them) goes
  // into a list per row, and the rows are then dealt out to the columns in increasing order,
  // so every column comes out sorted without a sort. K is symmetric: column c has as many
  // entries as row c.
  const auto first_of_edge = [&](int h) { return mesh.twin(h) < 0 || h < mesh.twin(h); };
  std::vector<int> start(n + 1, 0);
  for (int h = 0; h < nh; ++h)
    if (first_of_edge(h)) ++start[mesh.tail(h) + 1], ++start[mesh.head(h) + 1];
  for (int v = 0; v < n; ++v) start[v + 1] += start[v];
  std::vector<int> fill(start.begin(), start.end() - 1), other(start[n]);
  std::vector<double> term(start[n]);
  for (int h = 0; h < nh; ++h) {
    if (!first_of_edge(h)) continue;
    const int a = mesh.tail(h), b = mesh.head(h), t = mesh.twin(h);
    double w = -(0.5 * cot[h]);
    if (t >= 0) w += -(0.5 * cot[t]);
    other[fill[a]] = b, term[fill[a]++] = w;
    other[fill[b]] = a, term[fill[b]++] = w;
  }
  Eigen::SparseMatrix<double> K(n, n);
  K.resizeNonZeros(start[n] + n);
  int* outer = K.outerIndexPtr();
  int* inner = K.innerIndexPtr();
  double* value = K.valuePtr();
  for (int c = 0; c <= n; ++c) outer[c] = start[c] + c;
  for (int c = 0; c < n; ++c) fill[c] = outer[c];
  for (int r = 0; r < n; ++r) {
    inner[fill[r]] = r, value[fill[r]++] = diagonal[r];  // column r's rows below r came before
    for (int i = start[r]; i < start[r + 1]; ++i) {
      const int c = other[i];
      // A second entry (r, c) in one column: two edges join r and c. Their terms must be
      // summed in halfedge order: leave it to the definition.
      if (fill[c] > outer[c] && inner[fill[c] - 1] == r) return laplacian_of_triplets(mesh, cot, diagonal);
      inner[fill[c]] = r, value[fill[c]++] = term[i];
    }
  }
  return K;
}

Eigen::SparseMatrix<double> cotan_laplacian(const SurfaceMesh& mesh) { return cotan_laplacian(mesh, halfedge_cotangents(mesh)); }

Eigen::SparseMatrix<double> cover_cotan_laplacian(const BranchedCover& cover, const SurfaceMesh& base) {
  if (base.num_faces() != cover.base_faces)
    throw InternalError("cover_cotan_laplacian: the base has " + std::to_string(base.num_faces()) +
                        " faces but the cover was built on " + std::to_string(cover.base_faces));
  const std::vector<double> base_cot = halfedge_cotangents(base);
  std::vector<double> cot(cover.mesh.num_halfedges());
  for (int H = 0; H < cover.mesh.num_halfedges(); ++H)
    cot[H] = base_cot[3 * cover.base_face(SurfaceMesh::face_of(H)) + SurfaceMesh::corner_of(H)];
  return cotan_laplacian(cover.mesh, cot);
}

}  // namespace bcs
