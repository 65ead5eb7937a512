#pragma once
// A set of cover faces as a mesh of its own, in the cover's own metric: patch vertex i sits
// at the base position of its cover vertex's base vertex, so lengths, angles and cotangents
// measured on the patch are the cover's (the covering map is a local isometry), whatever
// realization the cover is shown in. Corner i of patch face j is corner i of cover face
// face[j]; twins are kept where both faces are in the set, the rest is the patch's boundary.
#include <string>
#include <vector>

#include "core/cover/branched_cover.h"
#include "core/mesh/surface_mesh.h"

namespace bcs {

struct RegionPatch {
  SurfaceMesh mesh;
  std::vector<int> vertex;  // per patch vertex: its cover vertex
  std::vector<int> face;    // per patch face: its cover face
  std::vector<int> local;   // per cover vertex: its patch vertex, -1 outside the patch
};

// `faces`: distinct cover face ids (InternalError otherwise). `base`: the cover base.
RegionPatch region_patch(const BranchedCover& cover, const SurfaceMesh& base, const std::vector<int>& faces);

// "" when the patch is one connected piece with Euler characteristic `chi` and `loops`
// boundary loops, no vertex pinched (every vertex on one fan); else what is wrong, for a
// message ("it has 2 boundary loops, not 1"). A disk is (1, 1), an annulus (0, 2).
std::string region_shape_problem(const SurfaceMesh& patch, int chi, int loops);

// "" when no face has its three corners on one boundary loop, else the reason ("a face has
// its three corners on one of its boundaries"). A chart sends a boundary loop onto a circle or
// a straight side, and a target shape onto a rim: such a face would be a fin across the rim,
// or flat.
std::string boundary_face_problem(const SurfaceMesh& patch);

// The faces whose three vertices satisfy `inside` (per cover vertex).
std::vector<int> faces_within(const SurfaceMesh& mesh, const std::vector<char>& inside);

// `faces` without its ears: faces with two or three edges on the set's boundary, removed
// until none is left (each removal keeps the topology of a set without pinched vertices; the
// faces' vertices stay
// closed: no face outside has all three vertices among them). An ear has all three corners
// on the boundary (boundary_face_problem).
std::vector<int> without_ears(const SurfaceMesh& mesh, std::vector<int> faces);

}  // namespace bcs
