#pragma once
// The cut graph of a base mesh for an N-RoSy field (paper section 4.1, docs/math.md section 4).
//
// Region growing: a breadth-first spanning tree of the dual graph from a seed face (by
// default the face farthest, in dual-graph steps, from every face touching a singular
// vertex; ties go to the smallest face id). Combing: face g reached from f gets the layer
// offset r_g = (r_f + gap(f->g)) mod N, so layer l of face f carries direction
// (l + r_f) mod N and the layer gap (r_f + gap(f->g) - r_g) mod N is 0 on every tree edge.
// The cut graph is the set of primal edges the tree does not cross; the essential cut graph
// keeps the edges whose layer gap is non-zero. A base mesh with several components gets one
// seed (and one tree) per component.
//
// The offsets alone decide the cover (any offsets give an isomorphic one); the tree records
// how they were found and is what the construction steps show. Editing (edit_cut_graph.h)
// changes offsets of single faces and keeps `layer_gap` in step, not the tree.
#include <vector>

#include "core/field/matching.h"
#include "core/mesh/surface_mesh.h"

namespace bcs {

struct CutGraph {
  int N = 1;
  std::vector<int> seeds;            // one per base component, in order of their smallest face
  std::vector<int> order;            // faces in the order region growing reached them
  std::vector<int> parent_halfedge;  // per face: halfedge of the parent face crossing into it; -1 at a seed
  std::vector<int> offset;           // per face: r_f in 0..N-1
  std::vector<int> layer_gap;        // per edge, canonical direction (face(h) -> face(twin h)), 0..N-1
  std::vector<char> in_tree;         // per edge: crossed by the dual spanning tree

  // Layer l of face(h) is glued across h to layer (l + crossing_layer_gap(h)) mod N of face(twin h).
  int crossing_layer_gap(const SurfaceMesh& mesh, int h) const {
    const int e = mesh.edge(h);
    return mesh.edge_halfedge(e) == h ? layer_gap[e] : (N - layer_gap[e]) % N;
  }
};

// Per face: dual-graph distance (steps) to the nearest face with a vertex whose k != 0;
// all -1 when there is no singular vertex.
std::vector<int> dual_distance_to_singularities(const SurfaceMesh& mesh, const std::vector<int>& k);

// `k`: index numerators per vertex (singularities.h). `seed` >= 0 replaces the automatic seed
// of its component. `keep_cut` (per edge, optional): edges the tree must not cross, so they
// stay in the cut graph (rearrange_cut_graph.h); they must not disconnect the dual graph.
// Throws CoverError for a seed out of range, a mesh with boundary edges, or keep_cut edges that
// cut the surface apart.
CutGraph grow_cut_graph(const SurfaceMesh& mesh, const EdgeMatching& matching, const std::vector<int>& k,
                        int seed = -1, const std::vector<char>* keep_cut = nullptr);

// layer_gap from the offsets (after offsets changed).
void recompute_layer_gaps(const SurfaceMesh& mesh, const EdgeMatching& matching, CutGraph& cut);

std::vector<int> cut_graph_edges(const SurfaceMesh& mesh, const CutGraph& cut);        // not in the tree
std::vector<int> essential_cut_graph_edges(const CutGraph& cut);                        // layer gap != 0

}  // namespace bcs
