#pragma once
// A short system of primal loops on a closed connected surface (the greedy homotopy basis of
// Erickson & Whittlesey 2005): T is the shortest-path tree of the vertices from `root` by
// the given halfedge lengths; C is a maximum spanning tree of the dual edges not in T,
// weighted by the length of the loop each edge would close (its two tree paths and itself);
// each of the 2g edges in neither tree closes one loop: the edge and the tree paths from its
// ends to where they meet. Among the loops through the root that form a basis of the
// fundamental group these are the shortest ones (the greedy choice is optimal there), and
// each is two shortest paths and an edge, so it is simple and bends only where the paths
// meet. Lengths that make a region expensive keep the loops out of it wherever a basis can
// avoid it (a basis can always avoid finitely many disjoint disks).
//
// A loop is returned as primal halfedges with head(h_i) == tail(h_{i+1}), closed, like
// HomologyBasis::primal_loops. `halfedge_length` has one positive length per halfedge,
// equal on both halfedges of an edge. Throws MeshError (one line) unless the mesh is closed
// and connected; InternalError for lengths of the wrong size or a root out of range.
#include <vector>

#include "core/mesh/surface_mesh.h"

namespace bcs {

std::vector<std::vector<int>> shortest_primal_loops(const SurfaceMesh& m, const std::vector<double>& halfedge_length,
                                                    int root);

}  // namespace bcs
