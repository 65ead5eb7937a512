#include "core/cover/cut_graph.h"

#include <string>

#include "core/common/error.h"
#include "core/mesh/topology.h"

namespace bcs {

std::vector<int> dual_distance_to_singularities(const SurfaceMesh& mesh, const std::vector<int>& k) {
  const int nf = mesh.num_faces();
  std::vector<int> dist(nf, -1);
  std::vector<int> queue;
  queue.reserve(nf);
  for (int f = 0; f < nf; ++f) {
    const auto& t = mesh.triangle(f);
    if (k[t[0]] != 0 || k[t[1]] != 0 || k[t[2]] != 0) {
      dist[f] = 0;
      queue.push_back(f);
    }
  }
  for (size_t q = 0; q < queue.size(); ++q) {
    const int f = queue[q];
    for (int c = 0; c < 3; ++c) {
      const int t = mesh.twin(SurfaceMesh::halfedge(f, c));
      if (t < 0) continue;
      const int g = SurfaceMesh::face_of(t);
      if (dist[g] < 0) {
        dist[g] = dist[f] + 1;
        queue.push_back(g);
      }
    }
  }
  return dist;
}


CutGraph grow_cut_graph(const SurfaceMesh& mesh, const EdgeMatching& matching, const std::vector<int>& k,
                        int seed, const std::vector<char>* keep_cut) {
  const int nf = mesh.num_faces();
  const int N = matching.N;
  if (seed >= nf)
    throw CoverError("seed face " + std::to_string(seed) + " does not exist: the mesh has " + std::to_string(nf) +
                     " faces (ids are 0-based)");
  for (int h = 0; h < mesh.num_halfedges(); ++h)
    if (mesh.twin(h) < 0)
      throw CoverError("the base mesh has boundary edges (halfedge " + std::to_string(h) +
                       "): branched covers need a closed surface; add --fill-holes");
  if (static_cast<int>(k.size()) != mesh.num_vertices())
    throw InternalError("grow_cut_graph: " + std::to_string(k.size()) + " indices for " +
                        std::to_string(mesh.num_vertices()) + " vertices");

  int ncomp = 0;
  const std::vector<int> comp = face_components(mesh, &ncomp);  // numbered by smallest face
  const std::vector<int> dist = dual_distance_to_singularities(mesh, k);
  CutGraph cut;
  cut.N = N;
  cut.seeds.assign(ncomp, -1);
  for (int f = 0; f < nf; ++f) {
    int& s = cut.seeds[comp[f]];
    if (s < 0 || dist[f] > dist[s]) s = f;
  }
  if (seed >= 0) cut.seeds[comp[seed]] = seed;

  cut.order.reserve(nf);
  cut.parent_halfedge.assign(nf, -1);
  cut.offset.assign(nf, 0);
  cut.in_tree.assign(mesh.num_edges(), 0);
  std::vector<char> reached(nf, 0);
  for (int s : cut.seeds) {
    size_t q = cut.order.size();
    reached[s] = 1;
    cut.order.push_back(s);
    for (; q < cut.order.size(); ++q) {
      const int f = cut.order[q];
      for (int c = 0; c < 3; ++c) {
        const int h = SurfaceMesh::halfedge(f, c);
        const int g = SurfaceMesh::face_of(mesh.twin(h));
        if (reached[g] || (keep_cut && (*keep_cut)[mesh.edge(h)])) continue;
        reached[g] = 1;
        cut.parent_halfedge[g] = h;
        cut.offset[g] = (cut.offset[f] + matching.crossing_gap(mesh, h)) % N;
        cut.in_tree[mesh.edge(h)] = 1;
        cut.order.push_back(g);
      }
    }
  }
  if (static_cast<int>(cut.order.size()) != nf)
    throw CoverError("the edges kept in the cut graph separate " + std::to_string(nf - cut.order.size()) +
                     " faces from the seed: they must not cut the surface apart");
  recompute_layer_gaps(mesh, matching, cut);
  return cut;
}

void recompute_layer_gaps(const SurfaceMesh& mesh, const EdgeMatching& matching, CutGraph& cut) {
  const int N = cut.N;
  cut.layer_gap.assign(mesh.num_edges(), 0);
  for (int e = 0; e < mesh.num_edges(); ++e) {
    const int h = mesh.edge_halfedge(e);
    const int t = mesh.twin(h);
    if (t < 0) continue;
    const int f = SurfaceMesh::face_of(h), g = SurfaceMesh::face_of(t);
    cut.layer_gap[e] = ((cut.offset[f] + matching.gap[e] - cut.offset[g]) % N + N) % N;
  }
}

std::vector<int> cut_graph_edges(const SurfaceMesh& mesh, const CutGraph& cut) {
  std::vector<int> out;
  for (int e = 0; e < mesh.num_edges(); ++e)
    if (!cut.in_tree[e] && !mesh.is_boundary_edge(e)) out.push_back(e);
  return out;
}

std::vector<int> essential_cut_graph_edges(const CutGraph& cut) {
  std::vector<int> out;
  for (int e = 0; e < static_cast<int>(cut.layer_gap.size()); ++e)
    if (cut.layer_gap[e] != 0) out.push_back(e);
  return out;
}

}  // namespace bcs
