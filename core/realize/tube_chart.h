#pragma once
// Patches of a mesh and their flat charts, for the tube realization: a docking station's disk
// is charted onto the unit disk, a tube's annulus onto the flat cylinder [0, 2 pi) x [0, 1].
// Both charts are Tutte embeddings (interior vertices harmonic with positive, symmetric
// weights: Floater's mean value weights, symmetrised) onto a convex boundary, so they are
// bijective whatever the triangles look like (Tutte 1963, Floater 2003); the weights come
// from the patch's own positions, which for a cover patch are its base positions (the
// covering map is a local isometry).
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <Eigen/Sparse>

#include "core/mesh/surface_mesh.h"

namespace bcs {

// The faces of a mesh as a mesh of their own: twins kept where both faces are in the patch.
struct FacePatch {
  SurfaceMesh mesh;
  std::vector<int> vertex;        // per patch vertex: its vertex in the source
  std::vector<int> face;          // per patch face: its face in the source
  std::vector<int> local_vertex;  // per source vertex: its patch vertex, -1 outside
};
FacePatch extract_faces(const SurfaceMesh& source, const std::vector<int>& faces);

// Topology of a patch: one connected piece with `chi` and `loops` boundary loops and no
// pinched vertex. Returns "" when it is so, else a short reason ("2 boundary loops, 1 wanted").
std::string patch_shape_problem(const SurfaceMesh& patch, int chi, int loops);

// Boundary loops as vertex lists (the patch on the left, i.e. counter-clockwise seen from the
// normals), each starting at its smallest halfedge's tail.
std::vector<std::vector<int>> boundary_vertex_loops(const SurfaceMesh& patch);

// K = D - W with symmetrised mean value weights: symmetric, positive semidefinite, positive
// off-diagonal weights (an M-matrix). Throws MeshError for a degenerate face.
Eigen::SparseMatrix<double> mean_value_laplacian(const SurfaceMesh& mesh);

// Disk patch onto the ellipse x^2 + (y / b)^2 <= 1 fitted to its shape (b = the rim's
// extent across its main direction over its extent along it, clamped to [0.15, 1]: a
// sausage-shaped disk round a long path is charted with far less stretch than onto a
// circle): the rim counter-clockwise by chord length from its vertex farthest along the main
// direction (at (1, 0)), spaced by arc length on the ellipse; the interior harmonic. Throws
// CoverError unless the patch is a disk.
std::vector<Eigen::Vector2d> disk_chart(const SurfaceMesh& disk);

// Annulus patch onto the flat cylinder: s = 0 on the loop through `outer` vertices, s = 1 on
// the other, theta in [0, 2 pi) increasing counter-clockwise around the outer loop (chord
// length along both loops, theta = 0 where a shortest interior path joins them, the seam).
struct AnnulusChart {
  std::vector<double> s, theta;  // per patch vertex
  std::vector<int> outer_loop, inner_loop;  // patch vertices in order of increasing theta
};
// Throws CoverError unless the patch is an annulus with one loop made of `outer` vertices.
AnnulusChart annulus_chart(const SurfaceMesh& annulus, const std::vector<char>& outer);

}  // namespace bcs
