#include "core/cover/construction_steps.h"

#include <algorithm>

namespace bcs {

namespace {

// The base cut along the edges with a non-zero layer gap: corners of a base vertex are joined
// across every other edge of its fan, so each run between two essential edges is one vertex.
void cut_open(const SurfaceMesh& base, const CutGraph& cut, ConstructionSteps& s) {
  const int nh = base.num_halfedges();
  std::vector<int> vertex_of(nh, -1);  // per halfedge: cut-open vertex of its tail corner
  auto essential = [&](int h) { return cut.layer_gap[base.edge(h)] != 0; };
  for (int v = 0; v < base.num_vertices(); ++v) {
    const int h0 = base.vertex_halfedge(v);
    if (h0 < 0) continue;
    // Start right after an essential crossing if there is one, so runs do not wrap.
    int start = h0, h = h0;
    do {
      if (essential(SurfaceMesh::prev(h))) {
        start = base.twin(SurfaceMesh::prev(h));
        break;
      }
      h = base.twin(SurfaceMesh::prev(h));
    } while (h != h0);
    int id = static_cast<int>(s.cut_open_base_vertex.size());
    s.cut_open_base_vertex.push_back(v);
    h = start;
    do {
      vertex_of[h] = id;
      const int p = SurfaceMesh::prev(h);
      h = base.twin(p);
      if (h != start && essential(p)) {
        id = static_cast<int>(s.cut_open_base_vertex.size());
        s.cut_open_base_vertex.push_back(v);
      }
    } while (h != start);
  }
  std::vector<std::array<int, 3>> tris(base.num_faces());
  for (int f = 0; f < base.num_faces(); ++f)
    for (int i = 0; i < 3; ++i) tris[f][i] = vertex_of[3 * f + i];
  std::vector<int> twin = base.twins();
  for (int h = 0; h < nh; ++h)
    if (essential(h)) twin[h] = -1;
  std::vector<Vec3> pos(s.cut_open_base_vertex.size());
  for (size_t i = 0; i < pos.size(); ++i) pos[i] = base.position(s.cut_open_base_vertex[i]);
  s.cut_open = SurfaceMesh::from_gluing(std::move(pos), std::move(tris), std::move(twin));
}

}  // namespace

ConstructionSteps construction_steps(const SurfaceMesh& base, const CutGraph& cut) {
  ConstructionSteps s;
  s.N = cut.N;
  s.seeds = cut.seeds;
  s.growth_order = cut.order;
  s.offset = cut.offset;
  std::vector<int> rank(base.num_faces(), 0);
  for (size_t i = 0; i < cut.order.size(); ++i) {
    const int f = cut.order[i];
    rank[f] = static_cast<int>(i);
    s.growth_edge.push_back(cut.parent_halfedge[f] < 0 ? -1 : base.edge(cut.parent_halfedge[f]));
  }
  s.cut_edges = cut_graph_edges(base, cut);
  s.essential_edges = essential_cut_graph_edges(cut);
  for (int e : s.essential_edges) s.essential_gaps.push_back(cut.layer_gap[e]);
  cut_open(base, cut, s);
  s.stitch_order = s.essential_edges;
  auto closed_at = [&](int e) {
    const int h = base.edge_halfedge(e);
    return std::max(rank[SurfaceMesh::face_of(h)], rank[SurfaceMesh::face_of(base.twin(h))]);
  };
  std::stable_sort(s.stitch_order.begin(), s.stitch_order.end(),
                   [&](int a, int b) { return closed_at(a) < closed_at(b); });
  return s;
}

}  // namespace bcs
