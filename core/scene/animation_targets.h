#pragma once
// Choosing what to inflate by a click: the picked cover face (of the realized cover, drawn at
// the realized positions) names the nearest ramification point or handle loop, measured from
// the face's centroid in those positions, so the target is the one the user sees there.
#include <vector>

#include "core/cover/branched_cover.h"

namespace bcs {

// The ramification point (ramification_points: e > 1) nearest the face; -1 when the cover
// has none. Throws CoverError for a face that does not exist.
int ramification_point_near(const BranchedCover& cover, const std::vector<Vec3>& positions, int face);

// The index of the handle loop (cover_handle_loops) along an edge of the face (the first such
// loop), else the one with an edge (its midpoint) nearest the face; -1 without loops. Throws
// CoverError for a face that does not exist.
int handle_loop_near(const SurfaceMesh& cover_mesh, const std::vector<std::vector<int>>& loops,
                     const std::vector<Vec3>& positions, int face);

}  // namespace bcs
