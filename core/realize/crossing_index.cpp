#include "core/realize/crossing_index.h"

#include <algorithm>
#include <string>

#include "core/common/error.h"
#include "core/realize/self_intersections.h"
#include "core/realize/triangle_intersection.h"

namespace bcs {

namespace {

bool share_vertex(const std::array<int, 3>& a, const std::array<int, 3>& b) {
  for (int x : a)
    if (x == b[0] || x == b[1] || x == b[2]) return true;
  return false;
}

TriangleCorners corners(const std::vector<Vec3>& p, const std::array<int, 3>& t) { return {&p[t[0]], &p[t[1]], &p[t[2]]}; }

std::vector<Aabb> boxes_of(const std::vector<Vec3>& p, const std::vector<std::array<int, 3>>& t) {
  std::vector<Aabb> boxes(t.size());
  for (size_t f = 0; f < t.size(); ++f) boxes[f] = Aabb::around(p[t[f][0]], p[t[f][1]], p[t[f][2]]);
  return boxes;
}

void check_finite(const Vec3& x) {
  if (!x.allFinite()) throw MeshError("a vertex position is not finite: the realization cannot be checked for self-intersections");
}

}  // namespace

CrossingIndex::CrossingIndex(std::vector<Vec3> positions, std::vector<std::array<int, 3>> triangles)
    : positions_(std::move(positions)), triangles_(std::move(triangles)) {
  const int n = static_cast<int>(positions_.size());
  for (const Vec3& x : positions_) check_finite(x);
  for (size_t f = 0; f < triangles_.size(); ++f)
    for (int c : triangles_[f])
      if (c < 0 || c >= n)
        throw MeshError("triangle " + std::to_string(f) + " names vertex " + std::to_string(c) + " of " + std::to_string(n));
  tree_ = AabbTree(boxes_of(positions_, triangles_));
  pairs_ = self_intersecting_pairs(positions_, triangles_, tree_);
}

bool CrossingIndex::fits(const std::vector<Vec3>& positions, const std::vector<std::array<int, 3>>& triangles) const {
  return !triangles_.empty() && positions == positions_ && triangles == triangles_;
}

std::vector<int> CrossingIndex::moved_by(const std::vector<Vec3>& after) const {
  if (after.size() != positions_.size())
    throw MeshError(std::to_string(after.size()) + " positions for a mesh of " + std::to_string(positions_.size()) + " vertices");
  std::vector<char> moved_vertex(after.size(), 0);
  for (size_t v = 0; v < after.size(); ++v)
    if (after[v] != positions_[v]) {
      check_finite(after[v]);
      moved_vertex[v] = 1;
    }
  std::vector<int> moved;
  for (int f = 0; f < static_cast<int>(triangles_.size()); ++f) {
    const std::array<int, 3>& t = triangles_[f];
    if (moved_vertex[t[0]] || moved_vertex[t[1]] || moved_vertex[t[2]]) moved.push_back(f);
  }
  return moved;
}

std::vector<char> CrossingIndex::flags_of(const std::vector<int>& moved) const {
  std::vector<char> chosen(triangles_.size(), 0);
  for (int f : moved) chosen[f] = 1;
  return chosen;
}

long long CrossingIndex::crossings_now(const std::vector<int>& moved) const {
  if (moved.empty() || pairs_.empty()) return 0;
  const std::vector<char> chosen = flags_of(moved);
  long long count = 0;
  for (const auto& [i, j] : pairs_) count += chosen[i] || chosen[j];
  return count;
}

template <class Visit>
void CrossingIndex::for_each_crossing_of(const std::vector<Vec3>& after, const std::vector<int>& moved,
                                         const std::vector<char>& chosen, Visit&& visit) const {
  if (moved.empty()) return;
  std::vector<Aabb> boxes(moved.size());
  std::vector<signed char> axis(moved.size());
  for (size_t k = 0; k < moved.size(); ++k) {
    const std::array<int, 3>& t = triangles_[moved[k]];
    boxes[k] = Aabb::around(after[t[0]], after[t[1]], after[t[2]]);
    axis[k] = static_cast<signed char>(projection_axis(corners(after, t)));
  }
  bool go = true;
  // The moved triangles against each other, where they now are.
  const AabbTree own(boxes);
  own.for_each_overlapping_pair([&](int x, int y) {
    if (!go) return;
    const std::array<int, 3>&a = triangles_[moved[x]], &b = triangles_[moved[y]];
    if (share_vertex(a, b)) return;
    if (triangles_intersect(corners(after, a), axis[x], corners(after, b), axis[y])) go = visit(moved[x], moved[y]);
  });
  // Against the others, which are where the tree has them (and `after` places them the same):
  // both trees walked at once, skipping the tree's subtrees that hold moved triangles only
  // (the moved parts are mostly whole subtrees: a station, its tubes).
  const std::vector<int>& order = tree_.leaf_order();
  std::vector<int> unmoved_before(order.size() + 1, 0);  // per slot: unmoved triangles in slots before it
  for (size_t x = 0; x < order.size(); ++x) unmoved_before[x + 1] = unmoved_before[x] + !chosen[order[x]];
  own.for_each_overlapping_pair_with(
      tree_, [&](int first, int count) { return go && unmoved_before[first + count] > unmoved_before[first]; },
      [&](int k, int g) {
        if (!go || chosen[g]) return;
        const std::array<int, 3>&a = triangles_[moved[k]], &b = triangles_[g];
        if (share_vertex(a, b)) return;
        const TriangleCorners t = corners(positions_, b);
        if (triangles_intersect(corners(after, a), axis[k], t, projection_axis(t))) go = visit(moved[k], g);
      });
}

long long CrossingIndex::crossings_at(const std::vector<Vec3>& after, const std::vector<int>& moved,
                                      long long stop_above) const {
  const std::vector<char> chosen = flags_of(moved);
  long long count = 0;
  for_each_crossing_of(after, moved, chosen, [&](int, int) { return ++count <= stop_above || stop_above < 0; });
  return count;
}

bool CrossingIndex::adds_crossings(const std::vector<Vec3>& after) const {
  const std::vector<int> moved = moved_by(after);
  const long long now = crossings_now(moved);
  const std::vector<char> chosen = flags_of(moved);
  std::vector<std::pair<int, int>> found;
  for_each_crossing_of(after, moved, chosen, [&](int f, int g) {
    found.emplace_back(std::min(f, g), std::max(f, g));
    return static_cast<long long>(found.size()) <= now;
  });
  const bool adds = static_cast<long long>(found.size()) > now;
  last_after_.clear();
  last_pairs_.clear();
  if (!adds) last_after_ = after, last_pairs_ = std::move(found);
  return adds;
}

void CrossingIndex::update(const std::vector<Vec3>& positions) {
  const std::vector<int> moved = moved_by(positions);
  if (moved.empty()) return;
  if (2 * moved.size() > triangles_.size()) {  // one walk over the tree's pairs costs less then
    *this = CrossingIndex(positions, std::move(triangles_));
    return;
  }
  const std::vector<char> chosen = flags_of(moved);
  std::vector<std::pair<int, int>> pairs;
  for (const auto& [i, j] : pairs_)
    if (!chosen[i] && !chosen[j]) pairs.emplace_back(i, j);
  if (!last_after_.empty() && last_after_ == positions) {
    pairs.insert(pairs.end(), last_pairs_.begin(), last_pairs_.end());
  } else {
    for_each_crossing_of(positions, moved, chosen, [&](int f, int g) {
      pairs.emplace_back(std::min(f, g), std::max(f, g));
      return true;
    });
  }
  last_after_.clear();
  last_pairs_.clear();
  std::sort(pairs.begin(), pairs.end());
  pairs_ = std::move(pairs);
  positions_ = positions;
  // Refit for a few moves (a drag moves the same parts a little each time), then rebuild, so
  // parts dragged far from where the tree was built do not keep widening its boxes.
  constexpr int kRefits = 8;
  if (++refits_ < kRefits) {
    std::vector<std::pair<int, Aabb>> boxes;
    for (int f : moved) boxes.emplace_back(f, Aabb::around(positions_[triangles_[f][0]], positions_[triangles_[f][1]], positions_[triangles_[f][2]]));
    tree_.refit(boxes);
  } else {
    refits_ = 0;
    tree_ = AabbTree(boxes_of(positions_, triangles_));
  }
}

}  // namespace bcs
