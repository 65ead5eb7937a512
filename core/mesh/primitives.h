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

// Closed genus-g surface, g in 2..8: a thick plate with g holes (one row up to g = 3, two
// rows above), Catmull-Clark subdivided (at least once, so never blocky) and triangulated.
// Resolutions step by 4x; the nearest to target_faces is taken. Named "genusG".
TriangleSoup make_genus_surface(int genus, int target_faces = 8000);

// The single entry point by name: icosphere, torus, genus2 .. genus8. Throws Error listing
// the valid names for anything else.
TriangleSoup make_primitive(const std::string& name, int target_faces);
const std::vector<std::string>& primitive_names();

}  // namespace bcs
