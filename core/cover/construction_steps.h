#pragma once
// The construction as data, so a UI can step through it (paper's "visualize the construction
// process"): seed -> region growing -> cut graph -> essential cut graph -> cut -> replicate ->
// stitch. Everything refers to base ids; the cover itself is build_cover's.
//  - growth: faces in the order region growing reached them, with the base edge crossed to
//    reach each (-1 for a seed), and each face's combing offset;
//  - cut graph: primal edges the dual tree does not cross; essential: those with layer gap != 0
//    (gap given for crossing the edge's canonical halfedge, face(h) -> face(twin h));
//  - cut: the base cut open along the essential cut graph (same faces and face ids; a base
//    vertex splits into one vertex per run of its fan between essential edges; the essential
//    edges become boundary). Replicating it N times gives the layers, layer l of face f
//    carrying direction (l + offset[f]) mod N;
//  - stitch: the essential edges in the order they are glued back (by when region growing
//    reached the later of their two faces), each joining layer l to layer l + gap.
#include <vector>

#include "core/cover/cut_graph.h"

namespace bcs {

struct ConstructionSteps {
  int N = 1;
  std::vector<int> seeds;
  std::vector<int> growth_order;        // faces
  std::vector<int> growth_edge;         // per entry of growth_order: edge crossed, -1 at a seed
  std::vector<int> offset;              // per face
  std::vector<int> cut_edges;
  std::vector<int> essential_edges;     // in edge order
  std::vector<int> essential_gaps;      // per essential edge
  SurfaceMesh cut_open;                 // boundary = the essential cut graph
  std::vector<int> cut_open_base_vertex;  // per vertex of cut_open
  std::vector<int> stitch_order;        // essential edges
};

ConstructionSteps construction_steps(const SurfaceMesh& base, const CutGraph& cut);

}  // namespace bcs
