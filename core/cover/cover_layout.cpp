#include "core/cover/cover_layout.h"

#include <cmath>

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

std::vector<std::array<float, 3>> layer_colors(const BranchedCover& cover) {
  std::vector<std::array<float, 3>> palette(cover.N);
  for (int l = 0; l < cover.N; ++l) {
    // HSV with s = 0.6, v = 0.9, hue spread by the golden angle so neighbours differ.
    const double hue = std::fmod(l * 0.618033988749895, 1.0) * 6.0;
    const int i = static_cast<int>(hue);
    const double f = hue - i, v = 0.9, s = 0.6;
    const double p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
    const double rgb[6][3] = {{v, t, p}, {q, v, p}, {p, v, t}, {p, q, v}, {t, p, v}, {v, p, q}};
    palette[l] = {static_cast<float>(rgb[i % 6][0]), static_cast<float>(rgb[i % 6][1]), static_cast<float>(rgb[i % 6][2])};
  }
  std::vector<std::array<float, 3>> out(cover.mesh.num_faces());
  for (int cf = 0; cf < cover.mesh.num_faces(); ++cf) out[cf] = palette[cover.layer(cf)];
  return out;
}

}  // namespace bcs
