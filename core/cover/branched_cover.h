#pragma once
// The branched covering space of a closed base mesh for an N-RoSy field, built from the
// combing offsets and layer gaps of a cut graph (cut_graph.h, paper section 4, docs/math.md
// sections 4 and 5).
//
// Layout (a contract: the map file and the UI rely on it):
//  - cover face id = layer * F_base + base face; layer l of base face f carries direction
//    (l + offset[f]) mod N and lists the lifts of f's corners in f's cyclic order;
//  - cover halfedge 3 * (cover face) + i lies over base halfedge 3 * f + i and is glued to
//    layer (l + layer_gap) mod N of the neighbouring face (SurfaceMesh::from_gluing, so the
//    cover is a proper halfedge surface even where lifts form multi-edges);
//  - a base vertex v with fan shift s (= k_v mod N) has gcd(s, N) lifts; lift c is the one
//    holding layer c of the face of the base's vertex_halfedge(v). The R base vertices with
//    N lifts (regular, or k_v a multiple of N) come first, lift-major: lift c of the r-th of
//    them (in vertex order) is cover vertex c * R + r, so away from the essential cut graph
//    layer l uses block l. The lifts of each ramified base vertex follow, consecutive,
//    ramified vertices in vertex order. Positions are the base positions.
// Corners are identified only through edge gluings: the lifts of v come from walking its
// fan with the layer gaps, never from a union over all N x 3F corners. Per-face data (base
// face, layer, direction, component) is implicit in the ids; nothing is stored per face
// beyond the mesh itself.
#include <vector>

#include "core/cover/cut_graph.h"
#include "core/mesh/surface_mesh.h"

namespace bcs {

struct Ramification {
  int base_vertex = -1;
  int k = 0;          // index numerator of the base vertex (index k / N)
  int preimages = 0;  // gcd(k, N)
  int e = 1;          // ramification index N / gcd(k, N)
  std::vector<int> cover_vertices;
};

struct BranchedCover {
  int N = 1;
  int base_faces = 0;
  SurfaceMesh mesh;
  std::vector<int> offset;       // per base face: the combing offset r_f used
  std::vector<int> base_vertex;  // per cover vertex
  std::vector<Ramification> ramification;  // one per base vertex with k != 0, in vertex order
  int num_components = 0;

  // Vertex layout (see above), per base vertex: regular_rank[v] = r (or -1 for a ramified v),
  // ramified_first[v], lift_count[v] = gcd(k_v, N) (how many cover vertices lie over v).
  int regular_count = 0;
  std::vector<int> regular_rank, ramified_first, lift_count;
  // Components: cover face (l, f) is in component_first[c] + ((l - phase[f]) mod N) mod
  // component_modulus[c], c = base_component[f].
  std::vector<int> phase, base_component, component_first, component_modulus;

  int layer(int cover_face) const { return cover_face / base_faces; }
  int base_face(int cover_face) const { return cover_face % base_faces; }
  int cover_face(int layer, int base_face_id) const { return layer * base_faces + base_face_id; }
  int direction(int cover_face) const { return (layer(cover_face) + offset[base_face(cover_face)]) % N; }
  int component(int cover_face) const;
  // The lifts of base vertex v, in lift order.
  std::vector<int> cover_vertices_over(int v) const;
};

// `base` closed and manifold, `cut` from grow_cut_graph on it (or edited), `k` the index
// numerators per vertex. Throws CoverError for a base vertex whose fan does not close (open
// or pinched base) or ids beyond 32 bits, and InternalError if a fan's layer shift disagrees
// with k_v mod N (a bug).
BranchedCover build_cover(const SurfaceMesh& base, const CutGraph& cut, const std::vector<int>& k);

// Per cover face, materialised (for files and verification).
std::vector<int> cover_face_base_faces(const BranchedCover& cover);
std::vector<int> cover_face_layers(const BranchedCover& cover);
std::vector<int> cover_face_directions(const BranchedCover& cover);

}  // namespace bcs
