#include "core/mesh/repair/require_closed_manifold.h"

#include "core/common/error.h"
#include "core/common/plural.h"

namespace bcs {

std::vector<std::string> closed_manifold_problems(const ValidationReport& r) {
  std::vector<std::string> out;
  // "mesh has N things<rest>", when there are any.
  const auto has = [&](int n, const char* one, const char* many, const std::string& rest) {
    if (n) out.push_back("mesh has " + count_noun(n, one, many) + rest);
  };
  const std::string manifold = ": branched covers need a manifold surface; repair it in a modelling tool";
  int boundary_edges = 0;
  for (int l : r.boundary_loop_lengths) boundary_edges += l;

  if (r.F == 0) out.push_back("mesh has no faces: branched covers need a closed surface");
  has(r.invalid_faces, "face", "faces", " referring to vertices that do not exist: fix the file");
  has(r.nonfinite_vertices, "vertex", "vertices", " with NaN or infinite coordinates: fix the file");
  has(r.nonmanifold_edges, "non-manifold edge", "non-manifold edges", " (edges with more than two faces)" + manifold);
  has(r.nonmanifold_vertices, "non-manifold vertex", "non-manifold vertices",
      " (pinch points where separate fans of faces meet)" + manifold);
  if (!r.orientable)
    out.push_back("mesh is not orientable (a Moebius-like band): branched covers of N-RoSy fields need an orientable surface");
  has(r.boundary_loops(), "boundary loop", "boundary loops",
      " (" + count_noun(boundary_edges, "edge", "edges") + "): branched covers need a closed surface; add --fill-holes");
  if (r.orientable && !r.consistently_oriented)  // a non-orientable mesh is never consistent: said above
    out.push_back("mesh faces are not consistently oriented: branched covers need a consistent orientation; add --orient");
  if (r.components > 1)
    out.push_back("mesh has " + std::to_string(r.components) +
                  " components: fields and covers need one connected surface; add --largest-component");
  has(r.degenerate_faces, "degenerate (zero-area) face", "degenerate (zero-area) faces",
      ": tangent directions are undefined there; add --remove-degenerate");
  has(r.unused_vertices, "unused vertex", "unused vertices", " (in no face): add --drop-unused (it renumbers the vertices)");
  return out;
}

std::string closed_manifold_problem(const ValidationReport& r) {
  const std::vector<std::string> problems = closed_manifold_problems(r);
  return problems.empty() ? "" : problems.front();
}

SurfaceMesh require_closed_manifold(const TriangleSoup& soup) {
  const std::string problem = closed_manifold_problem(validate(soup));
  if (!problem.empty()) throw MeshError(problem);
  return SurfaceMesh::from_soup(soup);
}

}  // namespace bcs
