#include "core/mesh/repair/require_closed_manifold.h"

#include "core/common/error.h"
#include "core/common/plural.h"

namespace bcs {


std::string closed_manifold_problem(const ValidationReport& r) {
  if (r.F == 0) return "mesh has no faces: branched covers need a closed surface";
  if (r.invalid_faces)
    return "mesh has " + count_noun(r.invalid_faces, "face", "faces") +
           " referring to vertices that do not exist: fix the file";
  if (r.nonfinite_vertices)
    return "mesh has " + count_noun(r.nonfinite_vertices, "vertex", "vertices") +
           " with NaN or infinite coordinates: fix the file";
  if (r.nonmanifold_edges)
    return "mesh has " + count_noun(r.nonmanifold_edges, "non-manifold edge", "non-manifold edges") +
           " (edges with more than two faces): branched covers need a manifold surface; repair it "
           "in a modelling tool";
  if (r.nonmanifold_vertices)
    return "mesh has " + count_noun(r.nonmanifold_vertices, "non-manifold vertex", "non-manifold vertices") +
           " (pinch points where separate fans of faces meet): branched covers need a manifold "
           "surface; repair it in a modelling tool";
  if (!r.orientable)
    return "mesh is not orientable (a Moebius-like band): branched covers of N-RoSy fields need an "
           "orientable surface";
  if (r.boundary_loops()) {
    int edges = 0;
    for (int l : r.boundary_loop_lengths) edges += l;
    return "mesh has " + count_noun(r.boundary_loops(), "boundary loop", "boundary loops") + " (" +
           count_noun(edges, "edge", "edges") + "): branched covers need a closed surface; add --fill-holes";
  }
  if (!r.consistently_oriented)
    return "mesh faces are not consistently oriented: branched covers need a consistent orientation; "
           "add --orient";
  if (r.components > 1)
    return "mesh has " + std::to_string(r.components) +
           " components: fields and covers need one connected surface; add --largest-component";
  if (r.degenerate_faces)
    return "mesh has " + count_noun(r.degenerate_faces, "degenerate (zero-area) face", "degenerate (zero-area) faces") +
           ": tangent directions are undefined there; add --remove-degenerate";
  if (r.unused_vertices)
    return "mesh has " + count_noun(r.unused_vertices, "unused vertex", "unused vertices") +
           " (in no face): add --drop-unused (it renumbers the vertices)";
  return "";
}

SurfaceMesh require_closed_manifold(const TriangleSoup& soup) {
  const std::string problem = closed_manifold_problem(validate(soup));
  if (!problem.empty()) throw MeshError(problem);
  return SurfaceMesh::from_soup(soup);
}

}  // namespace bcs
