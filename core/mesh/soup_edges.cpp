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
  const int nf = static_cast<int>(soup.triangles.size());
  SoupEdges se;
  se.edge_of.assign(3 * static_cast<std::size_t>(nf), -1);
  // Bucket halfedges by their smaller endpoint (counting sort), then order each bucket by
  // the larger one: linear time apart from the small per-vertex sorts. Each bucket holds
  // (larger endpoint, halfedge) pairs, so the sorts read no face (a 200k-face soup is checked
  // in the page between frames: issue 12).
  std::vector<int> start(nv + 1, 0);
  std::vector<char> proper(nf);
  for (int f = 0; f < nf; ++f) {
    const auto& t = soup.triangles[f];
    if (!(proper[f] = is_proper_face(t, nv))) continue;
    for (int c = 0; c < 3; ++c) ++start[std::min(t[c], t[(c + 1) % 3]) + 1];
  }
  for (int v = 0; v < nv; ++v) start[v + 1] += start[v];
  std::vector<std::pair<int, int>> bucket(start[nv]);  // (larger endpoint, halfedge)
  {
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (int f = 0; f < nf; ++f) {
      if (!proper[f]) continue;
      const auto& t = soup.triangles[f];
      for (int c = 0; c < 3; ++c) {
        const auto [lo, hi] = std::minmax(t[c], t[(c + 1) % 3]);
        bucket[fill[lo]++] = {hi, 3 * f + c};
      }
    }
  }
  se.halfedges.resize(bucket.size());
  se.first.reserve(bucket.size() / 2 + 2);  // a closed manifold has two halfedges per edge
  se.vertices.reserve(bucket.size() / 2 + 1);
  for (int v = 0; v < nv; ++v) {
    const auto b = bucket.begin() + start[v], e = bucket.begin() + start[v + 1];
    std::sort(b, e);
    for (auto p = b; p < e; ++p) {
      const int i = static_cast<int>(p - bucket.begin());
      if (p == b || p->first != p[-1].first) {
        se.first.push_back(i);
        se.vertices.push_back({v, p->first});
      }
      se.halfedges[i] = p->second;
      se.edge_of[p->second] = static_cast<int>(se.vertices.size()) - 1;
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
