#pragma once
// The gate in front of fields and covers: they need a closed, connected, orientable,
// consistently oriented manifold with finite coordinates, no degenerate faces and no unused
// vertices. Anything else is refused with a MeshError of ONE line that says what is wrong
// and which repair option fixes it (or that none can), e.g.
//   mesh has 1 boundary loop (56 edges): branched covers need a closed surface; add --fill-holes
#include <optional>
#include <string>
#include <vector>

#include "core/common/error.h"
#include "core/mesh/repair/repair.h"

#include "core/mesh/repair/validate.h"
#include "core/mesh/surface_mesh.h"
#include "core/mesh/triangle_soup.h"

namespace bcs {

// One problem that rules the mesh out: what is wrong, and the repair that fixes it when one
// does, as data (a page offers it as a button labelled `repair_label`, the CLI names its
// option in `line`).
struct MeshProblem {
  std::string what;          // "mesh has 1 boundary loop (4 edges): branched covers need a closed surface"
  std::optional<RepairKind> repair;
  std::string repair_label;  // "Fill 1 hole and open"; empty without a repair
  std::string line;          // `what` with the CLI's fix: "...; add --fill-holes"
};
std::vector<MeshProblem> closed_manifold_problem_list(const ValidationReport& r);

// The refusal of a mesh that a repair fixes: what() is problem.line (the CLI's wording).
struct RepairableMeshError : MeshError {
  explicit RepairableMeshError(MeshProblem p) : MeshError(p.line), problem(std::move(p)) {}
  MeshProblem problem;
};

// Every problem that rules the mesh out, one line each (MeshProblem::line), the most basic
// first (the text report of validation_report_format.h lists them all).
std::vector<std::string> closed_manifold_problems(const ValidationReport& r);
// The first of them; empty when the mesh is acceptable.
std::string closed_manifold_problem(const ValidationReport& r);

// Throws MeshError with closed_manifold_problem(r) unless it is empty (RepairableMeshError
// when a repair fixes that problem).
void require_closed_manifold(const ValidationReport& r);
// require_closed_manifold(validate(soup)), then the soup as a mesh.
SurfaceMesh require_closed_manifold(const TriangleSoup& soup);

}  // namespace bcs
