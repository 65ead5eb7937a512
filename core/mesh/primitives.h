#pragma once
// Built-in closed surfaces with good triangle quality at a chosen resolution. Each returns a
// closed, manifold, consistently oriented (outward normals) triangle soup named after itself.
// `target_faces` is approximate (the nearest resolution the construction allows); throws
// bcs::Error outside [8, 2'000'000].
#include <string>
#include <vector>

#include "core/mesh/triangle_soup.h"

namespace bcs {

TriangleSoup make_icosphere(int target_faces = 1280);
// Ring torus around the z axis: major radius R, tube radius r; grid cells split along the
// shorter diagonal so triangles stay close to equilateral.
TriangleSoup make_torus(int target_faces = 2048, double major_radius = 1.0, double minor_radius = 0.4);

}  // namespace bcs
