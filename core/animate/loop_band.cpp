#include "core/animate/loop_band.h"

namespace bcs {

LoopBand loop_band(const BranchedCover& cover, const SurfaceMesh& base, const std::vector<int>& loop,
                   const std::vector<double>& distance, double width) {
  const SurfaceMesh& m = cover.mesh;
  std::vector<char> inside(m.num_vertices(), 0);
  for (int v = 0; v < m.num_vertices(); ++v) inside[v] = distance[v] <= 0.5 * width;
  for (int v : loop)
    for (int h : m.outgoing_halfedges(v)) inside[m.head(h)] = 1;
  LoopBand b;
  b.patch = region_patch(cover, base, without_ears(m, faces_within(m, inside)));
  b.problem = region_shape_problem(b.patch.mesh, 0, 2);
  if (b.problem.empty()) b.problem = boundary_face_problem(b.patch.mesh);
  return b;
}

}  // namespace bcs
