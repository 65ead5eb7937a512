#pragma once
// The self-intersections of a realization: unordered pairs of triangles that share a point
// but no vertex. Triangles are closed (their boundary included), so touching counts: a
// corner on another triangle, an edge along another's face, coplanar overlaps, coincident
// copies (layers placed on top of each other). Triangles that share a vertex id are
// adjacent and never counted, even where they also meet elsewhere; distinct vertices at the
// same place (lifts of one base vertex on different layers) do not make triangles adjacent.
// Exact (triangle_intersection.h): no tolerance; an AABB tree finds the candidate pairs.
#include <array>
#include <memory>
#include <utility>
#include <vector>

#include "core/mesh/surface_mesh.h"
#include "core/realize/aabb_tree.h"

namespace bcs {

// Throws MeshError for a triangle naming a vertex out of range or a position that is not finite.
long long count_self_intersections(const std::vector<Vec3>& positions, const std::vector<std::array<int, 3>>& triangles);
long long count_self_intersections(const SurfaceMesh& mesh);
// The intersecting pairs with at least one triangle in `which` (distinct ids): what a change
// to those triangles alone can add or remove, without the cost of the whole count.
long long count_intersections_of(const std::vector<Vec3>& positions, const std::vector<std::array<int, 3>>& triangles,
                                 const std::vector<int>& which);
// The pairs themselves (i < j), sorted.
std::vector<std::pair<int, int>> self_intersecting_pairs(const std::vector<Vec3>& positions,
                                                         const std::vector<std::array<int, 3>>& triangles);
// The same with the tree already built, over the triangles' boxes (Aabb::around their corners)
// in triangle order, for a caller that keeps it (crossing_index.h).
std::vector<std::pair<int, int>> self_intersecting_pairs(const std::vector<Vec3>& positions,
                                                         const std::vector<std::array<int, 3>>& triangles,
                                                         const AabbTree& tree);

// The count in pieces, for a caller that spreads it over frames (a scene job): the
// constructor builds the tree (throws as count_self_intersections); each step() counts for
// about `budget_ms` and returns true once every pair was decided. count() is the number so
// far, the full count once done().
struct IntersectionScan;
class SelfIntersectionCount {
 public:
  SelfIntersectionCount(std::vector<Vec3> positions, const std::vector<std::array<int, 3>>& triangles);
  ~SelfIntersectionCount();
  bool step(double budget_ms);
  bool done() const { return done_; }
  long long count() const { return count_; }

 private:
  std::unique_ptr<IntersectionScan> scan_;
  long long count_ = 0;
  bool done_ = false;
};

}  // namespace bcs
