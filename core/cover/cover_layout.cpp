#include "core/cover/cover_layout.h"

namespace bcs {

std::vector<Vec3> stacked_positions(const BranchedCover& cover, double spacing) {
  const SurfaceMesh& m = cover.mesh;
  std::vector<double> height(m.num_vertices(), 0.0);
  std::vector<int> count(m.num_vertices(), 0);
  for (int h = 0; h < m.num_halfedges(); ++h) {
    height[m.tail(h)] += cover.layer(SurfaceMesh::face_of(h));
    ++count[m.tail(h)];
  }
  std::vector<Vec3> p = m.positions();
  for (int v = 0; v < m.num_vertices(); ++v)
    if (count[v] > 0) p[v].z() += spacing * height[v] / count[v];
  return p;
}

}  // namespace bcs
