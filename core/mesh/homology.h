#pragma once
// Homology generators of a closed connected surface by tree-cotree (Eppstein 2003;
// Erickson & Whittlesey 2005): a spanning tree C of the faces (shortest paths between face
// centroids from a root face), a spanning tree T of the vertices over edges not in C (the
// maximum spanning tree by the length of the dual loop an edge would close: the greedy
// choice that keeps the dual loops short); each of the 2g edges in neither gives one
// generator.
//
// A generator is returned as a closed DUAL loop: halfedge h means "cross from face(h) to
// face(twin(h))"; consecutive entries chain (face(twin(h_i)) == face(h_{i+1})) and the last
// crosses back into the first's face. Its first entry crosses the generator's own edge, the
// rest follow C. The matching PRIMAL loop (for display) runs along the same edge and then T:
// halfedges with head(h_i) == tail(h_{i+1}), closed. The dual loops form a basis of H1(S, Z),
// as do the primal loops; the field code measures holonomy along the dual ones.
// Throws MeshError (one line) unless the mesh is closed and connected.
#include <memory>
#include <string>
#include <vector>

#include "core/mesh/surface_mesh.h"

namespace bcs {

struct DualLoop {
  std::vector<int> halfedges;
};

struct HomologyBasis {
  std::vector<DualLoop> dual_loops;            // 2g, generator i
  std::vector<std::vector<int>> primal_loops;  // 2g, through the same edge as dual loop i
  std::vector<int> generator_edges;            // the edge of generator i (in neither tree)
};

// root_vertex < 0: the tail of halfedge 0; root_face: the cotree root.
HomologyBasis homology_generators(const SurfaceMesh& m, int root_vertex = -1, int root_face = 0);

// The same in pieces, for a caller that must not block (a 200k-face torus: 250 M instructions
// at once): the checks, the face tree C, the vertex tree T, the loops; one per step(). The
// result is homology_generators'. `m` must outlive it.
class SteppedHomology {
 public:
  explicit SteppedHomology(const SurfaceMesh& m, int root_vertex = -1, int root_face = 0);
  ~SteppedHomology();
  bool step();  // the next piece; true once done. Throws like homology_generators.
  bool done() const;
  std::string next_piece() const;  // "checks", "the face tree", "the vertex tree", "the loops"; "" when done
  HomologyBasis take();            // InternalError before done()

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// True when `loop` is a non-empty closed chain of dual crossings of m.
bool is_closed_dual_loop(const SurfaceMesh& m, const DualLoop& loop);
// True when `halfedges` is a non-empty closed chain of primal halfedges of m.
bool is_closed_primal_loop(const SurfaceMesh& m, const std::vector<int>& halfedges);

// Algebraic intersection number mod 2 of a dual loop with a primal loop: the parity of the
// number of (crossing, edge-use) pairs on the same edge. A well-defined pairing on homology.
int intersection_mod2(const SurfaceMesh& m, const DualLoop& dual, const std::vector<int>& primal);

}  // namespace bcs
