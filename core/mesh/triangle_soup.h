#pragma once
// An indexed triangle list exactly as read from a file, before any connectivity is built.
// Loaders produce it; validation inspects it (it may be non-manifold, open, inconsistent);
// SurfaceMesh::from_soup turns a well-formed one into a halfedge mesh.
#include <array>
#include <string>
#include <vector>

#include "core/mesh/vec3.h"

namespace bcs {

struct TriangleSoup {
  std::vector<Vec3> positions;                 // vertex id = index, 0-based, file order
  std::vector<std::array<int, 3>> triangles;   // face id = index; polygons fan-triangulated
  std::string name;                            // what the mesh is called (file stem, primitive)
};

}  // namespace bcs
