#include "core/mesh/soup_edges.h"

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <utility>

namespace bcs {

bool is_proper_face(const std::array<int, 3>& t, int n) {
  for (int c = 0; c < 3; ++c)
    if (t[c] < 0 || t[c] >= n) return false;
  return t[0] != t[1] && t[1] != t[2] && t[2] != t[0];
}

SoupEdges build_soup_edges(const TriangleSoup& soup) {
  const int nv = static_cast<int>(soup.positions.size());
  const int nh = 3 * static_cast<int>(soup.triangles.size());
  SoupEdges se;
  se.edge_of.assign(nh, -1);
  // Sort (edge key, halfedge) pairs: one pass groups the halfedges of every edge.
  std::vector<std::pair<std::uint64_t, int>> keyed;
  keyed.reserve(nh);
  for (int h = 0; h < nh; ++h) {
    if (!is_proper_face(soup.triangles[h / 3], nv)) continue;
    const int t = soup_tail(soup, h), d = soup_head(soup, h);
    const int a = std::min(t, d), b = std::max(t, d);
    keyed.emplace_back((static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint32_t>(b), h);
  }
  std::sort(keyed.begin(), keyed.end());
  se.halfedges.reserve(keyed.size());
  for (size_t i = 0; i < keyed.size(); ++i) {
    if (i == 0 || keyed[i].first != keyed[i - 1].first) {
      se.first.push_back(static_cast<int>(i));
      se.vertices.push_back({static_cast<int>(keyed[i].first >> 32),
                             static_cast<int>(keyed[i].first & 0xffffffffu)});
    }
    se.halfedges.push_back(keyed[i].second);
    se.edge_of[keyed[i].second] = static_cast<int>(se.vertices.size()) - 1;
  }
  se.first.push_back(static_cast<int>(keyed.size()));
  return se;
}

UnionFind::UnionFind(int n) : parent_(n), size_(n, 1) { std::iota(parent_.begin(), parent_.end(), 0); }

int UnionFind::find(int x) {
  while (parent_[x] != x) {
    parent_[x] = parent_[parent_[x]];
    x = parent_[x];
  }
  return x;
}

bool UnionFind::unite(int a, int b) {
  a = find(a);
  b = find(b);
  if (a == b) return false;
  if (size_[a] < size_[b]) std::swap(a, b);
  parent_[b] = a;
  size_[a] += size_[b];
  return true;
}

}  // namespace bcs
