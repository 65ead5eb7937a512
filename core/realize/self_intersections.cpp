#include "core/realize/self_intersections.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/common/error.h"
#include "core/realize/aabb_tree.h"
#include "core/realize/triangle_intersection.h"

namespace bcs {

namespace {

constexpr signed char kAxisUnknown = -2;

bool share_vertex(const std::array<int, 3>& a, const std::array<int, 3>& b) {
  for (int x : a)
    if (x == b[0] || x == b[1] || x == b[2]) return true;
  return false;
}

// visit(i, j) for each intersecting non-adjacent pair. The candidates' data is laid out in
// the tree's leaf order, so the scan reads memory mostly in sequence.
template <class Visit>
void for_each_intersection(const std::vector<Vec3>& p, const std::vector<std::array<int, 3>>& t, Visit&& visit) {
  const int n = static_cast<int>(p.size());
  for (const Vec3& x : p)
    if (!x.allFinite()) throw MeshError("a vertex position is not finite: the realization cannot be checked for self-intersections");
  std::vector<Aabb> boxes(t.size());
  for (size_t f = 0; f < t.size(); ++f) {
    for (int c : t[f])
      if (c < 0 || c >= n)
        throw MeshError("triangle " + std::to_string(f) + " names vertex " + std::to_string(c) + " of " + std::to_string(n));
    boxes[f] = Aabb::around(p[t[f][0]], p[t[f][1]], p[t[f][2]]);
  }
  const AabbTree tree(boxes);
  const std::vector<int>& order = tree.leaf_order();
  std::vector<std::array<int, 3>> tri(order.size());
  for (size_t x = 0; x < order.size(); ++x) tri[x] = t[order[x]];
  // Projection axes only for triangles that meet a non-adjacent candidate (most never do).
  std::vector<signed char> axis(order.size(), kAxisUnknown);
  const auto axis_of = [&](int x) {
    if (axis[x] == kAxisUnknown) axis[x] = static_cast<signed char>(projection_axis({&p[tri[x][0]], &p[tri[x][1]], &p[tri[x][2]]}));
    return static_cast<int>(axis[x]);
  };
  tree.for_each_overlapping_slot_pair([&](int x, int y) {
    const std::array<int, 3>&a = tri[x], &b = tri[y];
    if (share_vertex(a, b)) return;
    if (triangles_intersect({&p[a[0]], &p[a[1]], &p[a[2]]}, axis_of(x), {&p[b[0]], &p[b[1]], &p[b[2]]}, axis_of(y)))
      visit(order[x], order[y]);
  });
}

}  // namespace

long long count_self_intersections(const std::vector<Vec3>& positions, const std::vector<std::array<int, 3>>& triangles) {
  long long count = 0;
  for_each_intersection(positions, triangles, [&](int, int) { ++count; });
  return count;
}

long long count_self_intersections(const SurfaceMesh& mesh) { return count_self_intersections(mesh.positions(), mesh.triangles()); }

std::vector<std::pair<int, int>> self_intersecting_pairs(const std::vector<Vec3>& positions,
                                                         const std::vector<std::array<int, 3>>& triangles) {
  std::vector<std::pair<int, int>> pairs;
  for_each_intersection(positions, triangles, [&](int i, int j) { pairs.emplace_back(std::min(i, j), std::max(i, j)); });
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

}  // namespace bcs
