#include "core/mesh/short_loops.h"

#include <algorithm>
#include <limits>
#include <queue>
#include <string>

#include "core/common/error.h"
#include "core/mesh/soup_edges.h"  // UnionFind
#include "core/mesh/topology.h"

namespace bcs {

std::vector<std::vector<int>> shortest_primal_loops(const SurfaceMesh& m, const std::vector<double>& halfedge_length,
                                                    int root) {
  if (m.num_faces() == 0) throw MeshError("mesh has no faces: homology loops need a closed surface");
  for (int h = 0; h < m.num_halfedges(); ++h)
    if (m.twin(h) < 0) throw MeshError("mesh has a boundary: homology loops need a closed surface");
  if (count_components(m) != 1) throw MeshError("mesh is not connected: homology loops need one surface");
  if (static_cast<int>(halfedge_length.size()) != m.num_halfedges())
    throw InternalError("shortest_primal_loops: " + std::to_string(halfedge_length.size()) + " lengths for " +
                        std::to_string(m.num_halfedges()) + " halfedges");
  if (root < 0 || root >= m.num_vertices()) throw InternalError("shortest_primal_loops: root out of range");

  // T: Dijkstra from the root; up[v] runs from v to its parent.
  const int nv = m.num_vertices();
  std::vector<double> dist(nv, std::numeric_limits<double>::infinity());
  std::vector<int> up(nv, -1), depth(nv, -1);
  std::vector<char> done(nv, 0), in_t(m.num_edges(), 0);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> heap;
  dist[root] = 0;
  depth[root] = 0;
  heap.push({0.0, root});
  while (!heap.empty()) {
    const int v = heap.top().second;
    heap.pop();
    if (done[v]) continue;
    done[v] = 1;
    if (up[v] >= 0) {
      depth[v] = depth[m.head(up[v])] + 1;
      in_t[m.edge(up[v])] = 1;
    }
    for (int h : m.outgoing_halfedges(v)) {
      const int w = m.head(h);
      const double d = dist[v] + halfedge_length[h];
      if (!done[w] && d < dist[w]) {
        dist[w] = d;
        up[w] = m.twin(h);
        heap.push({d, w});
      }
    }
  }
  // C: the longest loops' edges join the faces first, so the edges left over close the
  // shortest loops.
  std::vector<std::pair<double, int>> candidates;
  for (int e = 0; e < m.num_edges(); ++e) {
    if (in_t[e]) continue;
    const int h = m.edge_halfedge(e);
    candidates.emplace_back(dist[m.tail(h)] + halfedge_length[h] + dist[m.head(h)], e);
  }
  std::sort(candidates.begin(), candidates.end(), [](const auto& a, const auto& b) {
    return a.first > b.first || (a.first == b.first && a.second < b.second);
  });
  UnionFind faces(m.num_faces());
  std::vector<std::pair<double, int>> left;
  for (const auto& c : candidates) {
    const int h = m.edge_halfedge(c.second);
    if (!faces.unite(SurfaceMesh::face_of(h), SurfaceMesh::face_of(m.twin(h)))) left.push_back(c);
  }
  // In increasing length through the root; each loop: along h from u to w, up from w to the
  // meeting vertex, down to u.
  std::reverse(left.begin(), left.end());
  std::vector<std::vector<int>> loops;
  for (const auto& [length, e] : left) {
    const int h = m.edge_halfedge(e);
    int a = m.head(h), b = m.tail(h);
    std::vector<int> from_a, from_b;
    while (depth[a] > depth[b]) from_a.push_back(up[a]), a = m.head(up[a]);
    while (depth[b] > depth[a]) from_b.push_back(up[b]), b = m.head(up[b]);
    while (a != b) {
      from_a.push_back(up[a]), a = m.head(up[a]);
      from_b.push_back(up[b]), b = m.head(up[b]);
    }
    std::vector<int> loop{h};
    loop.insert(loop.end(), from_a.begin(), from_a.end());
    for (auto it = from_b.rbegin(); it != from_b.rend(); ++it) loop.push_back(m.twin(*it));
    loops.push_back(std::move(loop));
  }
  const int chi = m.euler_characteristic();
  if (static_cast<int>(loops.size()) != 2 - chi)
    throw InternalError("shortest_primal_loops: " + std::to_string(loops.size()) + " loops on a surface of Euler characteristic " +
                        std::to_string(chi));
  return loops;
}

}  // namespace bcs
