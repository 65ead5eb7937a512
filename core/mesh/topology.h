#pragma once
// Topology of a SurfaceMesh (edge-manifold, consistently oriented by construction): face
// components, boundary loops, Euler characteristic and genus. For arbitrary soups (before a
// SurfaceMesh can be built) see repair/validate.h.
#include <vector>

#include "core/mesh/surface_mesh.h"

namespace bcs {

// Component id per face (faces joined across interior edges), numbered by smallest face.
std::vector<int> face_components(const SurfaceMesh& m, int* num_components = nullptr);
int count_components(const SurfaceMesh& m);

// Each loop lists its boundary halfedges in order: head of one is the tail of the next, the
// mesh's faces on their left. Loops start at their smallest halfedge id, sorted by it.
std::vector<std::vector<int>> boundary_loops(const SurfaceMesh& m);

struct ComponentTopology {
  int faces = 0, vertices = 0, edges = 0, chi = 0, boundary_loops = 0;
  int genus = 0;  // (2 - chi - boundary_loops) / 2
};
// Indexed by the ids of face_components. Unused vertices belong to no component.
std::vector<ComponentTopology> component_topology(const SurfaceMesh& m);

// Genus of a closed connected mesh, (2 - chi) / 2; throws MeshError (one line) otherwise.
int closed_genus(const SurfaceMesh& m);

}  // namespace bcs
