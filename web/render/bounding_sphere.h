#pragma once
// A sphere enclosing a surface, in the surface's coordinates: what the camera frames and its
// near and far planes enclose. Pure math (GLM and core), no GL.
#include <vector>

#include <glm/glm.hpp>

#include "core/mesh/surface_mesh.h"

namespace bcs::web {

struct BoundingSphere {
  glm::vec3 centre{0.0f};
  float radius = 1.0f;
};

// Centred on the bounding box, through the farthest point (radius 1 for a single point or none).
BoundingSphere bounding_sphere(const std::vector<Vec3>& points);
BoundingSphere bounding_sphere(const SurfaceMesh& mesh);  // of its vertices

}  // namespace bcs::web
