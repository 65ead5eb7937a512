#pragma once
// Shortest distances along the edges of a mesh (Dijkstra): a cheap geodesic distance for
// choosing regions (how far from the cut graph, from a handle). Lengths are given per
// halfedge so a cover can measure with its base's lengths (halfedge_lengths of the base,
// lifted like cover_cotan_laplacian's weights).
#include <limits>
#include <vector>

#include "core/cover/branched_cover.h"
#include "core/mesh/surface_mesh.h"

namespace bcs {

std::vector<double> halfedge_lengths(const SurfaceMesh& mesh);
// Cover halfedge 3 cf + i gets the length of base halfedge 3 base_face(cf) + i.
std::vector<double> cover_halfedge_lengths(const BranchedCover& cover, const SurfaceMesh& base);

// Per vertex: the distance to the nearest source (0 at sources, infinity where no path
// leads, or where it is longer than `limit`: the search stops there, so a region near the
// sources costs only its own size). Throws InternalError for a source out of range or
// lengths of the wrong size.
std::vector<double> edge_distances(const SurfaceMesh& mesh, const std::vector<double>& halfedge_length,
                                   const std::vector<int>& sources,
                                   double limit = std::numeric_limits<double>::infinity());

}  // namespace bcs
