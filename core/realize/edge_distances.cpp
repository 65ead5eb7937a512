#include "core/realize/edge_distances.h"

#include <functional>
#include <limits>
#include <queue>
#include <string>
#include <utility>

#include "core/common/error.h"

namespace bcs {

std::vector<double> halfedge_lengths(const SurfaceMesh& mesh) {
  std::vector<double> len(mesh.num_halfedges());
  for (int h = 0; h < mesh.num_halfedges(); ++h) len[h] = (mesh.position(mesh.head(h)) - mesh.position(mesh.tail(h))).norm();
  return len;
}

std::vector<double> cover_halfedge_lengths(const BranchedCover& cover, const SurfaceMesh& base) {
  const std::vector<double> base_len = halfedge_lengths(base);
  std::vector<double> len(cover.mesh.num_halfedges());
  for (int H = 0; H < cover.mesh.num_halfedges(); ++H)
    len[H] = base_len[3 * cover.base_face(SurfaceMesh::face_of(H)) + SurfaceMesh::corner_of(H)];
  return len;
}

std::vector<double> edge_distances(const SurfaceMesh& mesh, const std::vector<double>& halfedge_length,
                                   const std::vector<int>& sources, double limit) {
  const int nv = mesh.num_vertices();
  if (static_cast<int>(halfedge_length.size()) != mesh.num_halfedges())
    throw InternalError("edge_distances: " + std::to_string(halfedge_length.size()) + " lengths for " +
                        std::to_string(mesh.num_halfedges()) + " halfedges");
  // Steps as a CSR list by start vertex: every halfedge from its tail to its head, and a
  // boundary halfedge (no twin to walk back on) also from its head to its tail.
  std::vector<int> first(nv + 1, 0);
  for (int h = 0; h < mesh.num_halfedges(); ++h) {
    ++first[mesh.tail(h) + 1];
    if (mesh.is_boundary_halfedge(h)) ++first[mesh.head(h) + 1];
  }
  for (int v = 0; v < nv; ++v) first[v + 1] += first[v];
  std::vector<std::pair<int, double>> step(first[nv]);
  std::vector<int> fill(first.begin(), first.end() - 1);
  for (int h = 0; h < mesh.num_halfedges(); ++h) {
    step[fill[mesh.tail(h)]++] = {mesh.head(h), halfedge_length[h]};
    if (mesh.is_boundary_halfedge(h)) step[fill[mesh.head(h)]++] = {mesh.tail(h), halfedge_length[h]};
  }

  std::vector<double> dist(nv, std::numeric_limits<double>::infinity());
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  for (int s : sources) {
    if (s < 0 || s >= nv) throw InternalError("edge_distances: source " + std::to_string(s) + " out of range");
    dist[s] = 0;
    queue.push({0.0, s});
  }
  while (!queue.empty()) {
    const auto [d, v] = queue.top();
    queue.pop();
    if (d > dist[v]) continue;
    for (int i = first[v]; i < first[v + 1]; ++i) {
      const auto [w, len] = step[i];
      if (d + len < dist[w] && d + len <= limit) {
        dist[w] = d + len;
        queue.push({dist[w], w});
      }
    }
  }
  return dist;
}

}  // namespace bcs
