#include "core/realize/aabb_tree.h"

#include <algorithm>
#include <cmath>

namespace bcs {

namespace {
// One float ulp or more beyond the rounded value, without branches or libm: |f| 2^-23 is at
// least an ulp of f, so the rounded difference passes f - ulp (rounding is monotone); the
// tiny constant covers zero. Boxes grow by an ulp or two, which only adds candidates.
float down(double x) {
  const float f = static_cast<float>(x);
  return f - (std::abs(f) * 1.2e-7f + 1e-37f);
}
float up(double x) {
  const float f = static_cast<float>(x);
  return f + (std::abs(f) * 1.2e-7f + 1e-37f);
}
}  // namespace

Aabb Aabb::around(const Vec3& a, const Vec3& b, const Vec3& c) {
  Aabb box;
  for (int i = 0; i < 3; ++i) {
    box.lo[i] = down(std::min({a[i], b[i], c[i]}));
    box.hi[i] = up(std::max({a[i], b[i], c[i]}));
  }
  return box;
}

void Aabb::include(const Aabb& b) {
  for (int i = 0; i < 3; ++i) {
    lo[i] = std::min(lo[i], b.lo[i]);
    hi[i] = std::max(hi[i], b.hi[i]);
  }
}

AabbTree::AabbTree(const std::vector<Aabb>& boxes, int leaf_size) : leaf_size_(std::max(leaf_size, 1)) {
  if (boxes.empty()) return;
  std::vector<Item> items(boxes.size());
  for (size_t i = 0; i < boxes.size(); ++i) {
    const Aabb& b = boxes[i];
    items[i] = {{0.5f * (b.lo[0] + b.hi[0]), 0.5f * (b.lo[1] + b.hi[1]), 0.5f * (b.lo[2] + b.hi[2])}, static_cast<int>(i)};
  }
  nodes_.reserve(4 * boxes.size() / leaf_size_ + 2);
  order_.resize(items.size());
  sorted_.resize(items.size());
  build(0, size(), items, boxes);
}

// The items are partitioned in place; a node's box is its children's union, so each box is
// read once, at its leaf.
int AabbTree::build(int first, int count, std::vector<Item>& items, const std::vector<Aabb>& boxes) {
  const int id = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  nodes_[id].first = first;
  nodes_[id].count = count;
  if (count <= leaf_size_) {
    Aabb box = boxes[items[first].id];
    for (int x = first; x < first + count; ++x) {
      order_[x] = items[x].id;
      sorted_[x] = boxes[items[x].id];
      box.include(sorted_[x]);
    }
    nodes_[id].box = box;
    return id;
  }
  std::array<float, 3> lo = items[first].centre, hi = lo;
  for (int x = first; x < first + count; ++x)
    for (int i = 0; i < 3; ++i) {
      lo[i] = std::min(lo[i], items[x].centre[i]);
      hi[i] = std::max(hi[i], items[x].centre[i]);
    }
  int axis = 0;
  for (int i = 1; i < 3; ++i)
    if (hi[i] - lo[i] > hi[axis] - lo[axis]) axis = i;
  const int half = count / 2;
  const auto begin = items.begin() + first;
  std::nth_element(begin, begin + half, begin + count,
                   [axis](const Item& a, const Item& b) { return a.centre[axis] < b.centre[axis]; });
  const int left = build(first, half, items, boxes);
  const int right = build(first + half, count - half, items, boxes);
  Node& n = nodes_[id];
  n.left = left;
  n.right = right;
  n.box = nodes_[left].box;
  n.box.include(nodes_[right].box);
  return id;
}

}  // namespace bcs
