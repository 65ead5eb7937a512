#pragma once
// The self-intersections of a realization: unordered pairs of triangles that share a point
// but no vertex. Triangles are closed (their boundary included), so touching counts: a
// corner on another triangle, an edge along another's face, coplanar overlaps, coincident
// copies (layers placed on top of each other). Triangles that share a vertex id are
// adjacent and never counted, even where they also meet elsewhere; distinct vertices at the
// same place (lifts of one base vertex on different layers) do not make triangles adjacent.
// Exact (triangle_intersection.h): no tolerance; an AABB tree finds the candidate pairs.
#include <array>
#include <utility>
#include <vector>

#include "core/mesh/surface_mesh.h"

namespace bcs {

// Throws MeshError for a triangle naming a vertex out of range or a position that is not finite.
long long count_self_intersections(const std::vector<Vec3>& positions, const std::vector<std::array<int, 3>>& triangles);
long long count_self_intersections(const SurfaceMesh& mesh);
// The pairs themselves (i < j), sorted.
std::vector<std::pair<int, int>> self_intersecting_pairs(const std::vector<Vec3>& positions,
                                                         const std::vector<std::array<int, 3>>& triangles);

}  // namespace bcs
