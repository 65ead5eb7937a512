#pragma once
// The cover's homology generators, for showing its handles and choosing one to inflate:
// tree-cotree (core/mesh/homology.h) on each connected component of the cover, measured in
// the cover's own metric (region_patch.h), so the loops do not depend on the realization
// shown. A component of genus g gives 2 g loops; components in order of their smallest face.
#include <vector>

#include "core/cover/branched_cover.h"
#include "core/mesh/surface_mesh.h"

namespace bcs {

// Each loop: closed primal loop of cover halfedges (head of one = tail of the next), simple
// (no vertex twice). `base`: the cover base.
std::vector<std::vector<int>> cover_handle_loops(const BranchedCover& cover, const SurfaceMesh& base);

// The loop's vertices in order (the tail of each halfedge).
std::vector<int> loop_vertices(const SurfaceMesh& mesh, const std::vector<int>& loop);

}  // namespace bcs
