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

Eigen::SparseMatrix<double> cotan_laplacian(const SurfaceMesh& mesh, const std::vector<double>& cot) {
  const int n = mesh.num_vertices();
  std::vector<double> diagonal(n, 0.0);
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(2 * cot.size() + n);
  for (int h = 0; h < mesh.num_halfedges(); ++h) {
    const int a = mesh.tail(h), b = mesh.head(h);
    const double w = 0.5 * cot[h];
    entries.emplace_back(a, b, -w);
    entries.emplace_back(b, a, -w);
    diagonal[a] += w;
    diagonal[b] += w;
  }
  for (int v = 0; v < n; ++v) entries.emplace_back(v, v, diagonal[v]);
  Eigen::SparseMatrix<double> K(n, n);
  K.setFromTriplets(entries.begin(), entries.end());  // sums duplicates, keeps zero weights (the pattern stays the graph)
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
