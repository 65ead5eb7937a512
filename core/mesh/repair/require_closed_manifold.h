#pragma once
// The gate in front of fields and covers: they need a closed, connected, orientable,
// consistently oriented manifold with finite coordinates, no degenerate faces and no unused
// vertices. Anything else is refused with a MeshError of ONE line that says what is wrong
// and which repair option fixes it (or that none can), e.g.
//   mesh has 1 boundary loop (56 edges): branched covers need a closed surface; add --fill-holes
#include <string>
#include <vector>

#include "core/mesh/repair/validate.h"
#include "core/mesh/surface_mesh.h"
#include "core/mesh/triangle_soup.h"

namespace bcs {

// Every problem that rules the mesh out, one line each, the most basic first (the text report
// of validation_report_format.h lists them all).
std::vector<std::string> closed_manifold_problems(const ValidationReport& r);
// The first of them; empty when the mesh is acceptable.
std::string closed_manifold_problem(const ValidationReport& r);

// Throws MeshError with closed_manifold_problem(validate(soup)) unless it is empty.
SurfaceMesh require_closed_manifold(const TriangleSoup& soup);

}  // namespace bcs
