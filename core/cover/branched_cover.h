#pragma once
// The branched covering space of a closed base mesh for an N-RoSy field, built from the
// combing offsets and layer gaps of a cut graph (cut_graph.h, paper section 4, math.md).
//
// Layout (a contract: the map file and the UI rely on it):
//  - cover face id = layer * F_base + base face; layer l of base face f carries direction
//    (l + offset[f]) mod N and lists the lifts of f's corners in f's cyclic order;
//  - cover halfedge 3 * (cover face) + i lies over base halfedge 3 * f + i and is glued to
//    layer (l + layer_gap) mod N of the neighbouring face (SurfaceMesh::from_gluing, so the
//    cover is a proper halfedge surface even where lifts form multi-edges);
//  - cover vertices are numbered base vertex by base vertex: base vertex v of fan shift s
//    (s = k_v mod N) has gcd(s, N) lifts; lift c is the sheet holding layer c of the face of
//    the base's vertex_halfedge(v). Positions are the base vertex positions (colocated).
// Corners are identified only through edge gluings: the sheets at v come from walking its
// fan with the layer gaps, never from a union over all N x 3F corners.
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
  std::vector<int> base_face;    // per cover face
  std::vector<int> direction;    // per cover face, in 0..N-1
  std::vector<int> base_vertex;  // per cover vertex
  std::vector<Ramification> ramification;  // one per base vertex with k != 0, in vertex order
  int num_components = 0;
  std::vector<int> component;    // per cover face, 0..num_components-1 (from the layers' monodromy)

  int layer(int cover_face) const { return cover_face / base_faces; }
  int cover_face(int layer, int base_face_id) const { return layer * base_faces + base_face_id; }
};

// `base` closed and manifold, `cut` from grow_cut_graph on it (or edited), `k` the index
// numerators per vertex. Throws CoverError for a base vertex whose fan does not close, and
// InternalError if a fan's layer shift disagrees with k_v mod N (a bug).
BranchedCover build_cover(const SurfaceMesh& base, const CutGraph& cut, const std::vector<int>& k);

// The lifts of base vertices: first cover vertex id of each base vertex (V_base + 1 entries,
// last = V_cover); the cover's vertices of v are first[v] .. first[v + 1] - 1.
std::vector<int> cover_vertex_ranges(const BranchedCover& cover);

}  // namespace bcs
