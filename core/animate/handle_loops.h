#pragma once
// The cover's homology generators, for showing its handles and choosing one to inflate, on
// each connected component of the cover, measured in the cover's own metric (region_patch.h),
// so the loops do not depend on the realization shown. A component of genus g gives 2 g
// loops, a basis of its first homology; components in order of their smallest face.
//
// The loops keep clear of the ramification points where they can (a basis can always avoid
// finitely many points), and are short and straight, because handle inflation unfolds a band
// round the loop: a cone angle of 2 pi e inside the band is squeezed into the chart's 2 pi,
// and the faces round it lie nearly edge-on on the half torus (worst face cosine 0.03 on the
// 4-fold cover of a torus with a pair, against 0.70 with these loops).
//  - Edge lengths grow near the points: times 1 + 100 (1 - d / D) within D =
//    kLoopClearanceRings mean edges of one (d: edge-path distance to the nearest point).
//  - With those lengths, the shortest system of loops through the vertex farthest from the
//    points (short_loops.h: the greedy homotopy basis).
//  - Each loop tightened, kTighteningRounds times: the shortest loop (same lengths) homotopic
//    to it inside the band handle inflation would grow round it, run the same way round.
//    This takes out the bend where a greedy loop's two shortest paths meet, which otherwise
//    gives a hairpin whose band folds over itself.
#include <vector>

#include "core/cover/branched_cover.h"
#include "core/mesh/surface_mesh.h"

namespace bcs {

inline constexpr double kLoopClearanceRings = 4;  // mean edges round each ramification point

// Each loop: closed primal loop of cover halfedges (head of one = tail of the next), simple
// (no vertex twice). `base`: the cover base.
std::vector<std::vector<int>> cover_handle_loops(const BranchedCover& cover, const SurfaceMesh& base);

// The loop's vertices in order (the tail of each halfedge).
std::vector<int> loop_vertices(const SurfaceMesh& mesh, const std::vector<int>& loop);

}  // namespace bcs
