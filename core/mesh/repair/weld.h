#pragma once
// Merging coincident vertices (glTF splits vertices at seams; scans duplicate them).
//
// Vertices closer than `relative_tolerance` times the bounding-box diagonal (finite
// coordinates only) are merged, greedily in file order: each vertex joins the first earlier
// kept vertex within the tolerance. Kept vertices are renumbered 0.. in file order of their
// first occurrence; faces keep their ids and order (a face whose corners merge stays, so
// validation reports it as degenerate). Vertices with NaN/Inf coordinates are never merged.
#include <vector>

#include "core/mesh/triangle_soup.h"

namespace bcs {

struct WeldResult {
  TriangleSoup mesh;
  std::vector<int> old_to_new;  // for every input vertex, its id in `mesh`
};

WeldResult weld_vertices(const TriangleSoup& soup, double relative_tolerance = 1e-6);

}  // namespace bcs
