#pragma once
// Slicing faces along level lines of a piecewise-linear function: the refinement that gives
// the tube realization smooth rims (level lines of the distance to a component instead of a
// zigzag of edges) and tubes with rings (level lines of each annulus chart's s). A level
// point sits on each edge where the function crosses a level; each face is cut into the
// convex strips between consecutive levels (triangles, quads split by the shorter diagonal,
// or a pentagon fanned from its middle corner), oriented as their parent. Sub-faces lie in
// their parent face (a field carries over exactly), original vertex ids stay, new ones are
// appended; an edge with a NaN end is never cut, a face with a NaN corner is kept as it is.
#include <vector>

#include "core/mesh/surface_mesh.h"

namespace bcs {

struct LevelSlicing {
  TriangleSoup soup;
  std::vector<int> parent_face;  // per face: the face of the input it lies in
  std::vector<double> value;     // per vertex: the function (its level at a new vertex)
  struct Cut {
    int a = -1, b = -1;  // the input edge's ends
    double t = 0;        // the new vertex is (1 - t) a + t b
  };
  std::vector<Cut> cuts;  // per new vertex, in id order
  int vertices_added = 0, faces_added = 0;
};

// `value` per vertex of `mesh` (NaN: leave alone), `levels` increasing and further apart than
// 2 snap. A level within `snap` of a vertex's value passes through that vertex (no sliver
// next to it); a caller classifying faces by level must allow the same tolerance.
LevelSlicing slice_at_levels(const SurfaceMesh& mesh, const std::vector<double>& value, const std::vector<double>& levels,
                             double snap = 1e-9);

// j / rings for j = 1 .. rings - 1.
std::vector<double> ring_levels(int rings);

}  // namespace bcs
