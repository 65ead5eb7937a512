#include "core/mesh/repair/require_closed_manifold.h"

#include "core/common/plural.h"

namespace bcs {

namespace {

MeshProblem problem(std::string what, std::string line = "") {
  MeshProblem p;
  p.what = std::move(what);
  p.line = line.empty() ? p.what : std::move(line);
  return p;
}

// A problem `repair` fixes: the CLI line is `what` + `cli_fix`, the page's button `label`.
MeshProblem repairable(std::string what, const std::string& cli_fix, RepairKind repair, std::string label) {
  MeshProblem p = problem(what, what + cli_fix);
  p.repair = repair;
  p.repair_label = std::move(label);
  return p;
}

}  // namespace

std::vector<MeshProblem> closed_manifold_problem_list(const ValidationReport& r) {
  std::vector<MeshProblem> out;
  const auto count = [](int n, const char* one, const char* many) { return count_noun(n, one, many); };
  const std::string manifold = ": branched covers need a manifold surface; repair it in a modelling tool";
  int boundary_edges = 0;
  for (int l : r.boundary_loop_lengths) boundary_edges += l;

  if (r.F == 0) out.push_back(problem("mesh has no faces: branched covers need a closed surface"));
  if (r.invalid_faces)
    out.push_back(problem("mesh has " + count(r.invalid_faces, "face", "faces") +
                          " referring to vertices that do not exist: fix the file"));
  if (r.nonfinite_vertices)
    out.push_back(problem("mesh has " + count(r.nonfinite_vertices, "vertex", "vertices") +
                          " with NaN or infinite coordinates: fix the file"));
  if (r.nonmanifold_edges)
    out.push_back(problem("mesh has " + count(r.nonmanifold_edges, "non-manifold edge", "non-manifold edges") +
                          " (edges with more than two faces)" + manifold));
  if (r.nonmanifold_vertices)
    out.push_back(problem("mesh has " + count(r.nonmanifold_vertices, "non-manifold vertex", "non-manifold vertices") +
                          " (pinch points where separate fans of faces meet)" + manifold));
  if (!r.orientable)
    out.push_back(problem("mesh is not orientable (a Moebius-like band): branched covers of N-RoSy fields need an orientable surface"));
  if (const int loops = r.boundary_loops())
    out.push_back(repairable("mesh has " + count(loops, "boundary loop", "boundary loops") + " (" +
                                 count(boundary_edges, "edge", "edges") + "): branched covers need a closed surface",
                             "; add --fill-holes", RepairKind::fill_holes,
                             "Fill " + count(loops, "hole", "holes") + " and open"));
  if (r.orientable && !r.consistently_oriented)  // a non-orientable mesh is never consistent: said above
    out.push_back(repairable("mesh faces are not consistently oriented: branched covers need a consistent orientation",
                             "; add --orient", RepairKind::orient, "Orient the faces consistently and open"));
  if (r.components > 1)
    out.push_back(repairable("mesh has " + std::to_string(r.components) +
                                 " components: fields and covers need one connected surface",
                             "; add --largest-component", RepairKind::largest_component,
                             "Keep the largest of the " + std::to_string(r.components) + " components and open"));
  if (r.degenerate_faces)
    out.push_back(repairable("mesh has " +
                                 count(r.degenerate_faces, "degenerate (zero-area) face", "degenerate (zero-area) faces") +
                                 ": tangent directions are undefined there",
                             "; add --remove-degenerate", RepairKind::remove_degenerate,
                             "Fix " + count(r.degenerate_faces, "degenerate face", "degenerate faces") + " and open"));
  if (r.unused_vertices)
    out.push_back(repairable("mesh has " + count(r.unused_vertices, "unused vertex", "unused vertices") + " (in no face)",
                             ": add --drop-unused (it renumbers the vertices)", RepairKind::drop_unused,
                             "Drop " + count(r.unused_vertices, "unused vertex", "unused vertices") + " and open"));
  return out;
}

std::vector<std::string> closed_manifold_problems(const ValidationReport& r) {
  std::vector<std::string> out;
  for (const MeshProblem& p : closed_manifold_problem_list(r)) out.push_back(p.line);
  return out;
}

std::string closed_manifold_problem(const ValidationReport& r) {
  const std::vector<std::string> problems = closed_manifold_problems(r);
  return problems.empty() ? "" : problems.front();
}

void require_closed_manifold(const ValidationReport& r) {
  const std::vector<MeshProblem> problems = closed_manifold_problem_list(r);
  if (problems.empty()) return;
  if (problems.front().repair) throw RepairableMeshError(problems.front());
  throw MeshError(problems.front().line);
}

SurfaceMesh require_closed_manifold(const TriangleSoup& soup) {
  require_closed_manifold(validate(soup));
  return SurfaceMesh::from_soup(soup);
}

}  // namespace bcs
