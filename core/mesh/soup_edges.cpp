#include "core/mesh/soup_edges.h"

#include <algorithm>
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
  // Bucket halfedges by their smaller endpoint (counting sort), then order each bucket by
  // the larger one: linear time apart from the small per-vertex sorts.
  auto lo = [&](int h) { return std::min(soup_tail(soup, h), soup_head(soup, h)); };
  auto hi = [&](int h) { return std::max(soup_tail(soup, h), soup_head(soup, h)); };
  std::vector<int> start(nv + 1, 0);
  for (int h = 0; h < nh; ++h)
    if (is_proper_face(soup.triangles[h / 3], nv)) ++start[lo(h) + 1];
  for (int v = 0; v < nv; ++v) start[v + 1] += start[v];
  se.halfedges.resize(start[nv]);
  {
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (int h = 0; h < nh; ++h)
      if (is_proper_face(soup.triangles[h / 3], nv)) se.halfedges[fill[lo(h)]++] = h;
  }
  for (int v = 0; v < nv; ++v) {
    int* b = se.halfedges.data() + start[v];
    int* e = se.halfedges.data() + start[v + 1];
    std::sort(b, e, [&](int x, int y) { return hi(x) != hi(y) ? hi(x) < hi(y) : x < y; });
    for (int* p = b; p < e; ++p) {
      if (p == b || hi(*p) != hi(p[-1])) {
        se.first.push_back(static_cast<int>(p - se.halfedges.data()));
        se.vertices.push_back({v, hi(*p)});
      }
      se.edge_of[*p] = static_cast<int>(se.vertices.size()) - 1;
    }
  }
  se.first.push_back(static_cast<int>(se.halfedges.size()));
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
