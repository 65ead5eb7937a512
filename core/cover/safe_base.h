#pragma once
// Making the base safe for a simplicial cover (docs/math.md section 5): the N lifts of an edge
// that joins two singular vertices would join the same two cover vertices (multi-edges), so
// every such edge is split at its midpoint first. The split is exact for the field: sub-faces
// are coplanar with their parent and take its vector (converted through 3D, re-measured in the
// sub-face's frame), the midpoint gets index 0 and no other index changes. Original vertex ids
// are kept and midpoints appended; an unsplit face keeps its id (split_edges.h).
#include <string>
#include <vector>

#include "core/field/rosy_field.h"
#include "core/mesh/split_edges.h"
#include "core/mesh/surface_mesh.h"

namespace bcs {

struct SafeBase {
  SurfaceMesh mesh;
  RosyField field;
  std::vector<int> k;            // index numerators per vertex of `mesh`, re-measured
  std::vector<int> parent_face;  // per face of `mesh`: the input face it lies in
  int edges_split = 0, faces_added = 0, vertices_added = 0;
};

// `field` carried to a midpoint split of `mesh` (split_edges.h): sub-faces take their parent's
// vector, k is re-measured and checked (original vertices keep theirs, new ones get 0), else
// CoverError saying that `refinement` (e.g. "splitting the edges between singularities")
// moved an index off a pi/N tie. Counts filled from `split`.
SafeBase carry_field_to_split(const SurfaceMesh& mesh, const RosyField& field, const std::vector<int>& k,
                              const EdgeSplitResult& split, const std::string& refinement);

// Edges of `mesh` whose two endpoints have k != 0.
std::vector<int> singular_edges(const SurfaceMesh& mesh, const std::vector<int>& k);

// `k`: index numerators of `field` on `mesh`. With no such edge the input comes back as is.
// Throws CoverError if re-measuring the split field changes an index (a rotation sitting on
// the pi/N tie, where principal matching is ambiguous: re-solve the field).
SafeBase split_singular_edges(const SurfaceMesh& mesh, const RosyField& field, const std::vector<int>& k);

}  // namespace bcs
