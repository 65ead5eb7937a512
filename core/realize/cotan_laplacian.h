#pragma once
// The cotangent Laplacian of a triangle mesh (the stiffness matrix of piecewise-linear
// functions: u^T K u = sum over faces of area * |grad u|^2), positive semidefinite with
// K_ij = -(cot a_ij + cot b_ij) / 2 for an edge ij opposite the angles a_ij and b_ij, and
// K_ii = -sum_j K_ij. Every halfedge contributes its own face's cotangent, so the cover's
// multi-edges (two edges on the same two vertices) each count once.
//
// For a cover the weights are lifted from the base: cover halfedge 3 cf + i takes the
// cotangent of base halfedge 3 base_face(cf) + i. Layers placed by similarities (layer
// transforms, spreads) have the base's angles anyway, and a realization in progress
// (colocated, stacked, smoothed) would give stretched or sliver triangles along the cut
// graph; the base's metric is the cover's own (the covering map is a local isometry), well
// shaped and the same whatever the picture, so one factorisation serves every placement.
#include <vector>

#include <Eigen/Sparse>

#include "core/cover/branched_cover.h"
#include "core/mesh/surface_mesh.h"

namespace bcs {

// Per halfedge h: the cotangent of the angle opposite h in face(h), from the mesh's
// positions. Throws MeshError naming the first degenerate (zero-area) face.
std::vector<double> halfedge_cotangents(const SurfaceMesh& mesh);

// K from per-halfedge cotangents on `mesh`'s connectivity (cot.size() == 3 F).
Eigen::SparseMatrix<double> cotan_laplacian(const SurfaceMesh& mesh, const std::vector<double>& cot);
// K with weights from the mesh's own positions.
Eigen::SparseMatrix<double> cotan_laplacian(const SurfaceMesh& mesh);
// K of the cover with the base's weights (see above); `base` is the cover base it was built on.
Eigen::SparseMatrix<double> cover_cotan_laplacian(const BranchedCover& cover, const SurfaceMesh& base);

}  // namespace bcs
