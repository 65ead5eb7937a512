#pragma once
// A bounding-volume hierarchy of axis-aligned boxes (one per item: triangles, tube
// segments...): the items sorted along a Z-order (Morton) curve of their box centres, then
// halved recursively, with pair queries that visit only overlapping boxes. Boxes are closed and
// stored in floats rounded outwards, so they contain what they bound exactly and boxes that
// only touch overlap: a query never misses items that touch. Compact on purpose (28 bytes per
// item, 40 per node): fresh memory costs page faults, a large share of a build otherwise.
#include <array>
#include <utility>
#include <vector>

#include "core/mesh/vec3.h"

namespace bcs {

struct Aabb {
  std::array<float, 3> lo{0, 0, 0}, hi{0, 0, 0};
  // The smallest float box holding the points (rounded outwards).
  static Aabb around(const Vec3& a, const Vec3& b, const Vec3& c);
  void include(const Aabb& b);
  bool overlaps(const Aabb& b) const {
    return lo[0] <= b.hi[0] && b.lo[0] <= hi[0] && lo[1] <= b.hi[1] && b.lo[1] <= hi[1] && lo[2] <= b.hi[2] &&
           b.lo[2] <= hi[2];
  }
};

class AabbTree {
 public:
  // `leaf_size`: items per leaf at most (>= 1).
  explicit AabbTree(const std::vector<Aabb>& boxes, int leaf_size = 4);

  int size() const { return static_cast<int>(order_.size()); }
  // New boxes for some items (id, box), the nodes' boxes grown or shrunk to fit, the order
  // kept: queries stay exact, and cost more where items moved far from their neighbours in
  // the order (rebuild then).
  void refit(const std::vector<std::pair<int, Aabb>>& items);
  // Item ids in leaf order: items close in this order are close in space (callers can lay
  // their per-item data out in it).
  const std::vector<int>& leaf_order() const { return order_; }

  // visit(i, j) once for every unordered pair of distinct items whose boxes overlap (in no
  // particular order).
  template <class Visit>
  void for_each_overlapping_pair(Visit&& visit) const {
    for_each_overlapping_slot_pair([&](int x, int y) { visit(order_[x], order_[y]); });
  }
  // The same pairs as positions x, y in leaf_order() (for data laid out in that order).
  template <class Visit>
  void for_each_overlapping_slot_pair(Visit&& visit) const;
  // The same in pieces, for a caller that spreads the work over frames: `walk` keeps where it
  // stopped; each call takes at most `max_nodes` node pairs off its stack and returns true
  // once every pair was visited.
  struct PairWalk {
    std::vector<std::pair<int, int>> stack;
    bool started = false;
  };
  template <class Visit>
  bool walk_overlapping_slot_pairs(PairWalk& walk, long long max_nodes, Visit&& visit) const;
  // visit(i) for every item whose box overlaps `query`.
  template <class Visit>
  void for_each_overlapping(const Aabb& query, Visit&& visit) const;
  // visit(i, j) for every item i of this tree and j of `other` whose boxes overlap, walking
  // both trees at once (the top levels are met once, not once per item). `wanted(first,
  // count)` says whether other's items in slots first .. first + count of its leaf_order()
  // may matter; a subtree of `other` that does not is skipped whole.
  template <class Wanted, class Visit>
  void for_each_overlapping_pair_with(const AabbTree& other, Wanted&& wanted, Visit&& visit) const;

 private:
  struct Node {
    Aabb box;
    int left = -1, right = -1;  // children: both or neither
    int first = 0, count = 0;   // the subtree's items: order_[first .. first + count)
    bool leaf() const { return left < 0; }
  };
  int build(int first, int count);
  template <class Visit>
  void leaf_pairs(const Node& a, const Node& b, Visit& visit) const;
  // A pair walk's descent below overlapping nodes a (index ia) and b (ib), not both leaves:
  // split the larger, so the pairs shrink evenly.
  static void split_larger(const Node& a, int ia, const Node& b, int ib, std::vector<std::pair<int, int>>& stack) {
    if (b.leaf() || (!a.leaf() && a.count >= b.count)) {
      stack.push_back({a.left, ib});
      stack.push_back({a.right, ib});
    } else {
      stack.push_back({ia, b.left});
      stack.push_back({ia, b.right});
    }
  }

  std::vector<int> order_;    // item ids in leaf order
  std::vector<Aabb> sorted_;  // their boxes in leaf order (leaf scans read memory in sequence)
  std::vector<Node> nodes_;
  int leaf_size_ = 4;
};

template <class Visit>
void AabbTree::leaf_pairs(const Node& a, const Node& b, Visit& visit) const {
  for (int x = a.first; x < a.first + a.count; ++x)
    for (int y = (&a == &b ? x + 1 : b.first); y < b.first + b.count; ++y)
      if (sorted_[x].overlaps(sorted_[y])) visit(x, y);
}

template <class Visit>
void AabbTree::for_each_overlapping_slot_pair(Visit&& visit) const {
  PairWalk walk;
  walk_overlapping_slot_pairs(walk, -1, visit);
}

template <class Visit>
bool AabbTree::walk_overlapping_slot_pairs(PairWalk& walk, long long max_nodes, Visit&& visit) const {
  if (nodes_.empty()) return true;
  // A pair (a, a) stands for the pairs inside a's subtree.
  std::vector<std::pair<int, int>>& stack = walk.stack;
  if (!walk.started) stack = {{0, 0}}, walk.started = true;
  for (long long taken = 0; !stack.empty() && taken != max_nodes; ++taken) {
    const auto [ia, ib] = stack.back();
    stack.pop_back();
    const Node &a = nodes_[ia], &b = nodes_[ib];
    if (ia == ib) {
      if (a.leaf()) {
        leaf_pairs(a, a, visit);
      } else {
        stack.push_back({a.left, a.left});
        stack.push_back({a.right, a.right});
        stack.push_back({a.left, a.right});
      }
      continue;
    }
    if (!a.box.overlaps(b.box)) continue;
    if (a.leaf() && b.leaf()) leaf_pairs(a, b, visit);
    else split_larger(a, ia, b, ib, stack);
  }
  return stack.empty();
}

template <class Visit>
void AabbTree::for_each_overlapping(const Aabb& query, Visit&& visit) const {
  if (nodes_.empty()) return;
  // On the call's stack, not the heap (callers query once per triangle): halving keeps the
  // depth at most 32 for any int count, and the walk holds at most depth + 1 nodes.
  std::array<int, 64> stack;
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& n = nodes_[stack[--top]];
    if (!n.box.overlaps(query)) continue;
    if (!n.leaf()) {
      stack[top++] = n.left;
      stack[top++] = n.right;
      continue;
    }
    for (int x = n.first; x < n.first + n.count; ++x)
      if (sorted_[x].overlaps(query)) visit(order_[x]);
  }
}

template <class Wanted, class Visit>
void AabbTree::for_each_overlapping_pair_with(const AabbTree& other, Wanted&& wanted, Visit&& visit) const {
  if (nodes_.empty() || other.nodes_.empty()) return;
  std::vector<std::pair<int, int>> stack{{0, 0}};
  while (!stack.empty()) {
    const auto [ia, ib] = stack.back();
    stack.pop_back();
    const Node &a = nodes_[ia], &b = other.nodes_[ib];
    if (!a.box.overlaps(b.box) || !wanted(b.first, b.count)) continue;
    if (a.leaf() && b.leaf()) {
      for (int x = a.first; x < a.first + a.count; ++x)
        for (int y = b.first; y < b.first + b.count; ++y)
          if (sorted_[x].overlaps(other.sorted_[y])) visit(order_[x], other.order_[y]);
    } else {
      split_larger(a, ia, b, ib, stack);
    }
  }
}

}  // namespace bcs
