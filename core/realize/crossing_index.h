#pragma once
// The exact check of an edit that moves some triangles of a placed mesh (issue 10: a station
// move counts only where the placed triangles cross no more than before), without the cost of
// looking at the whole mesh on every try. The index keeps, for the positions it was built
// for: an AABB tree of every triangle and the list of every crossing pair (pairs as in
// self_intersections.h: closed triangles that share a point but no vertex id). Then for
// other positions `after`, the triangles that moved are those with a corner placed elsewhere,
// and the pairs a move can add or remove are those with a moved triangle:
//   - now: read off the list, no test;
//   - at `after`: the moved triangles' boxes queried against the tree (the others are where
//     the tree has them), the moved ones against each other in a small tree of their own.
// The answers are count_intersections_of's (self_intersections.h) for the same moved set, by
// construction: the same pairs decided by the same exact test; only which pairs are tried
// differs, and boxes that contain their triangles skip only pairs that cannot meet.
#include <array>
#include <utility>
#include <vector>

#include "core/mesh/vec3.h"
#include "core/realize/aabb_tree.h"

namespace bcs {

class CrossingIndex {
 public:
  CrossingIndex() = default;  // built for no mesh: fits() nothing
  // Throws MeshError as count_self_intersections does (a vertex out of range, a position not finite).
  CrossingIndex(std::vector<Vec3> positions, std::vector<std::array<int, 3>> triangles);

  bool empty() const { return triangles_.empty(); }
  // Whether the index was built (or updated) for exactly these positions and these triangles.
  bool fits(const std::vector<Vec3>& positions, const std::vector<std::array<int, 3>>& triangles) const;
  // Every crossing pair (i < j), sorted, at the index's positions.
  const std::vector<std::pair<int, int>>& pairs() const { return pairs_; }
  long long count() const { return static_cast<long long>(pairs_.size()); }

  // The triangles with a corner that `after` places elsewhere than the index (its moved set).
  // `after` must have one position per vertex; throws MeshError for a moved corner not finite.
  std::vector<int> moved_by(const std::vector<Vec3>& after) const;
  // The crossing pairs with a triangle of `moved` (distinct ids), at the index's positions.
  long long crossings_now(const std::vector<int>& moved) const;
  // The same pairs at `after`, where every triangle outside `moved` must be placed as in the
  // index (moved_by gives such a set). Counting stops once the count exceeds `stop_above`
  // (the caller needs no more: it returns stop_above + 1 then).
  long long crossings_at(const std::vector<Vec3>& after, const std::vector<int>& moved,
                         long long stop_above = -1) const;
  // Whether placing the triangles at `after` makes more pairs with a moved triangle cross than
  // now (what a station move may not do).
  bool adds_crossings(const std::vector<Vec3>& after) const;

  // Re-places the index at `positions` (same vertex count): the pairs of the moved triangles
  // are counted again and the tree rebuilt (all counted again where most moved), as a new
  // index would have them.
  void update(const std::vector<Vec3>& positions);

 private:
  // visit(f, g) for each crossing pair with f in `moved` (flagged in `chosen`) and g anywhere,
  // each unordered pair once, at `after`; stops when visit returns false.
  template <class Visit>
  void for_each_crossing_of(const std::vector<Vec3>& after, const std::vector<int>& moved, const std::vector<char>& chosen,
                            Visit&& visit) const;
  std::vector<char> flags_of(const std::vector<int>& moved) const;

  std::vector<Vec3> positions_;
  std::vector<std::array<int, 3>> triangles_;
  AabbTree tree_{std::vector<Aabb>{}};
  int refits_ = 0;  // updates that refitted the tree since it was built (a few, then rebuilt)
  std::vector<std::pair<int, int>> pairs_;
  // The last adds_crossings that counted every pair (a move that adds none): its positions
  // and pairs, so that update() to those positions (the move adopted) need not count again.
  // A cache: not for an index queried from two threads at once.
  mutable std::vector<Vec3> last_after_;
  mutable std::vector<std::pair<int, int>> last_pairs_;
};

}  // namespace bcs
