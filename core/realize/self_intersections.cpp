#include "core/realize/self_intersections.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/common/error.h"
#include "core/common/stopwatch.h"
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

void check_input(const std::vector<Vec3>& p, const std::vector<std::array<int, 3>>& t) {
  const int n = static_cast<int>(p.size());
  for (const Vec3& x : p)
    if (!x.allFinite()) throw MeshError("a vertex position is not finite: the realization cannot be checked for self-intersections");
  for (size_t f = 0; f < t.size(); ++f)
    for (int c : t[f])
      if (c < 0 || c >= n)
        throw MeshError("triangle " + std::to_string(f) + " names vertex " + std::to_string(c) + " of " + std::to_string(n));
}

std::vector<Aabb> boxes_of(const std::vector<Vec3>& p, const std::vector<std::array<int, 3>>& t) {
  check_input(p, t);
  std::vector<Aabb> boxes(t.size());
  for (size_t f = 0; f < t.size(); ++f) boxes[f] = Aabb::around(p[t[f][0]], p[t[f][1]], p[t[f][2]]);
  return boxes;
}

}  // namespace

// The candidates' data is laid out in the tree's leaf order, so the scan reads memory mostly
// in sequence; projection axes only for triangles that meet a non-adjacent candidate (most
// never do).
struct IntersectionScan {
  std::vector<Vec3> p;
  AabbTree tree;
  std::vector<std::array<int, 3>> tri;
  std::vector<signed char> axis;
  AabbTree::PairWalk walk;

  IntersectionScan(std::vector<Vec3> positions, const std::vector<std::array<int, 3>>& t)
      : p(std::move(positions)), tree(boxes_of(p, t)) {
    lay_out(t);
  }
  IntersectionScan(std::vector<Vec3> positions, const std::vector<std::array<int, 3>>& t, AabbTree built)
      : p(std::move(positions)), tree(std::move(built)) {
    check_input(p, t);
    lay_out(t);
  }
  void lay_out(const std::vector<std::array<int, 3>>& t) {
    const std::vector<int>& order = tree.leaf_order();
    tri.resize(order.size());
    for (size_t x = 0; x < order.size(); ++x) tri[x] = t[order[x]];
    axis.assign(order.size(), kAxisUnknown);
  }
  int axis_of(int x) {
    if (axis[x] == kAxisUnknown) axis[x] = static_cast<signed char>(projection_axis({&p[tri[x][0]], &p[tri[x][1]], &p[tri[x][2]]}));
    return static_cast<int>(axis[x]);
  }
  // visit(i, j) for each intersecting non-adjacent pair met in the next `max_nodes` node
  // pairs of the walk (-1: all); true once the walk is over.
  template <class Visit>
  bool scan(long long max_nodes, Visit&& visit) {
    const std::vector<int>& order = tree.leaf_order();
    return tree.walk_overlapping_slot_pairs(walk, max_nodes, [&](int x, int y) {
      const std::array<int, 3>&a = tri[x], &b = tri[y];
      if (share_vertex(a, b)) return;
      if (triangles_intersect({&p[a[0]], &p[a[1]], &p[a[2]]}, axis_of(x), {&p[b[0]], &p[b[1]], &p[b[2]]}, axis_of(y)))
        visit(order[x], order[y]);
    });
  }
};

namespace {

template <class Visit>
void for_each_intersection(const std::vector<Vec3>& p, const std::vector<std::array<int, 3>>& t, Visit&& visit) {
  IntersectionScan(p, t).scan(-1, visit);
}

std::vector<std::pair<int, int>> sorted_pairs(IntersectionScan&& scan) {
  std::vector<std::pair<int, int>> pairs;
  scan.scan(-1, [&](int i, int j) { pairs.emplace_back(std::min(i, j), std::max(i, j)); });
  std::sort(pairs.begin(), pairs.end());
  return pairs;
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
  return sorted_pairs(IntersectionScan(positions, triangles));
}

std::vector<std::pair<int, int>> self_intersecting_pairs(const std::vector<Vec3>& positions,
                                                         const std::vector<std::array<int, 3>>& triangles,
                                                         const AabbTree& tree) {
  if (tree.size() != static_cast<int>(triangles.size()))
    throw InternalError("self_intersecting_pairs: a tree of " + std::to_string(tree.size()) + " boxes for " +
                        std::to_string(triangles.size()) + " triangles");
  return sorted_pairs(IntersectionScan(positions, triangles, tree));
}

long long count_intersections_of(const std::vector<Vec3>& positions, const std::vector<std::array<int, 3>>& triangles,
                                 const std::vector<int>& which) {
  check_input(positions, triangles);
  const auto points = [&](int f) {
    const std::array<int, 3>& t = triangles[f];
    return std::array<const Vec3*, 3>{&positions[t[0]], &positions[t[1]], &positions[t[2]]};
  };
  std::vector<Aabb> boxes(which.size());
  std::vector<char> chosen(triangles.size(), 0);
  for (size_t k = 0; k < which.size(); ++k) {
    const auto q = points(which[k]);
    boxes[k] = Aabb::around(*q[0], *q[1], *q[2]);
    chosen[which[k]] = 1;
  }
  if (which.empty()) return 0;
  const AabbTree tree(boxes);
  long long count = 0;
  for (int f = 0; f < static_cast<int>(triangles.size()); ++f) {
    const auto a = points(f);
    int axis_a = -2;
    tree.for_each_overlapping(Aabb::around(*a[0], *a[1], *a[2]), [&](int k) {
      const int g = which[k];
      if (chosen[f] && g <= f) return;  // a pair of two chosen triangles once
      if (share_vertex(triangles[f], triangles[g])) return;
      if (axis_a == -2) axis_a = projection_axis(a);
      const auto b = points(g);
      if (triangles_intersect(a, axis_a, b, projection_axis(b))) ++count;
    });
  }
  return count;
}

SelfIntersectionCount::SelfIntersectionCount(std::vector<Vec3> positions, const std::vector<std::array<int, 3>>& triangles)
    : scan_(std::make_unique<IntersectionScan>(std::move(positions), triangles)) {}

SelfIntersectionCount::~SelfIntersectionCount() = default;

bool SelfIntersectionCount::step(double budget_ms) {
  // Node pairs per slice between looks at the clock: a few hundred microseconds of work.
  constexpr long long kSlice = 4096;
  const auto t0 = std::chrono::steady_clock::now();
  while (!done_) {
    done_ = scan_->scan(kSlice, [&](int, int) { ++count_; });
    if (ms_since(t0) >= budget_ms) break;
  }
  return done_;
}

}  // namespace bcs
