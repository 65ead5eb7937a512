#include "core/realize/aabb_tree.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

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

namespace {

// 10 bits of each coordinate interleaved: the item's place along a Z-order curve.
std::uint32_t spread_bits(std::uint32_t x) {
  x &= 0x3ff;
  x = (x | (x << 16)) & 0x030000ff;
  x = (x | (x << 8)) & 0x0300f00f;
  x = (x | (x << 4)) & 0x030c30c3;
  x = (x | (x << 2)) & 0x09249249;
  return x;
}

}  // namespace

AabbTree::AabbTree(const std::vector<Aabb>& boxes, int leaf_size) : leaf_size_(std::max(leaf_size, 1)) {
  if (boxes.empty()) return;
  const int n = static_cast<int>(boxes.size());
  std::array<float, 3> lo = boxes[0].lo, hi = boxes[0].hi;
  for (const Aabb& b : boxes)
    for (int i = 0; i < 3; ++i) {
      lo[i] = std::min(lo[i], b.lo[i]);
      hi[i] = std::max(hi[i], b.hi[i]);
    }
  // Items sorted along the Z-order curve of their centres (an LSD radix sort, 8 bits a pass):
  // halving a range of that order then splits space, so the build is a linear pass.
  std::vector<std::uint64_t> keys(n), other(n);
  for (int i = 0; i < n; ++i) {
    std::uint32_t code = 0;
    for (int a = 0; a < 3; ++a) {
      const float extent = hi[a] - lo[a];
      const float centre = 0.5f * (boxes[i].lo[a] + boxes[i].hi[a]);
      const float t = extent > 0 ? (centre - lo[a]) / extent : 0.0f;
      code |= spread_bits(static_cast<std::uint32_t>(std::clamp(t, 0.0f, 1.0f) * 1023.0f)) << a;
    }
    keys[i] = (static_cast<std::uint64_t>(code) << 32) | static_cast<std::uint32_t>(i);
  }
  for (int shift = 32; shift < 64; shift += 8) {
    std::array<int, 257> count{};
    for (std::uint64_t k : keys) ++count[((k >> shift) & 0xff) + 1];
    for (int b = 0; b < 256; ++b) count[b + 1] += count[b];
    for (std::uint64_t k : keys) other[count[(k >> shift) & 0xff]++] = k;
    keys.swap(other);
  }
  order_.resize(n);
  sorted_.resize(n);
  for (int x = 0; x < n; ++x) {
    order_[x] = static_cast<int>(keys[x] & 0xffffffffu);
    sorted_[x] = boxes[order_[x]];
  }
  nodes_.reserve(4 * boxes.size() / leaf_size_ + 2);
  build(0, n);
}

void AabbTree::refit(const std::vector<std::pair<int, Aabb>>& items) {
  if (items.empty()) return;
  std::vector<int> slot(order_.size());
  for (size_t x = 0; x < order_.size(); ++x) slot[order_[x]] = static_cast<int>(x);
  for (const auto& [id, box] : items) sorted_[slot[id]] = box;
  // Children come after their parent (the build is depth first), so a backward pass sees them first.
  for (int id = static_cast<int>(nodes_.size()) - 1; id >= 0; --id) {
    Node& n = nodes_[id];
    if (n.leaf()) {
      n.box = sorted_[n.first];
      for (int x = n.first + 1; x < n.first + n.count; ++x) n.box.include(sorted_[x]);
    } else {
      n.box = nodes_[n.left].box;
      n.box.include(nodes_[n.right].box);
    }
  }
}

// A node's box is its children's union, so each item's box is read once, at its leaf.
int AabbTree::build(int first, int count) {
  const int id = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  nodes_[id].first = first;
  nodes_[id].count = count;
  if (count <= leaf_size_) {
    Aabb box = sorted_[first];
    for (int x = first + 1; x < first + count; ++x) box.include(sorted_[x]);
    nodes_[id].box = box;
    return id;
  }
  const int half = count / 2;
  const int left = build(first, half);
  const int right = build(first + half, count - half);
  Node& node = nodes_[id];
  node.left = left;
  node.right = right;
  node.box = nodes_[left].box;
  node.box.include(nodes_[right].box);
  return id;
}

}  // namespace bcs
