#pragma once
// Splitting edges at their midpoints: the one refinement used by the field (representability)
// and the cover (no edge may join two singular vertices). Existing vertex ids are kept and
// each split edge appends one vertex; an unsplit face keeps its id, a split face keeps its id
// for its first sub-face and appends the others. Sub-faces are coplanar with their parent, so
// a per-face field can be copied exactly (convert through 3D vectors).
#include <vector>

#include "core/mesh/surface_mesh.h"

namespace bcs {

struct EdgeSplitResult {
  TriangleSoup soup;
  std::vector<int> parent_face;  // per new face: the face of the input it lies in
  std::vector<int> midpoint;     // per input edge: the vertex added on it, -1 if not split
  int vertices_added = 0;
  int faces_added = 0;
};

// `edges`: edge ids of `mesh` to split (duplicates ignored). A face with one split edge becomes
// 2 triangles, with two becomes 3 (the quad split by its shorter diagonal), with three 4.
EdgeSplitResult split_edges(const SurfaceMesh& mesh, const std::vector<int>& edges);

}  // namespace bcs
