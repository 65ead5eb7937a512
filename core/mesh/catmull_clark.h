#pragma once
// Catmull-Clark subdivision of a closed quad mesh, and its triangulation: how the genus-g
// primitives turn a blocky control mesh into a smooth surface with good triangles.
#include <array>
#include <vector>

#include "core/mesh/triangle_soup.h"

namespace bcs {

struct QuadMesh {
  std::vector<Vec3> positions;
  std::vector<std::array<int, 4>> quads;  // counter-clockwise about the outward normal
};

// One level: 4x the quads, orientation kept; old vertices keep their ids, then come edge
// points, then face points. Throws InternalError unless every edge has exactly two quads.
QuadMesh catmull_clark(const QuadMesh& m);

// Each quad split along its shorter diagonal into two triangles (same orientation).
TriangleSoup triangulate_quads(const QuadMesh& m);

}  // namespace bcs
