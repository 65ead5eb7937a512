#include "core/mesh/geometry.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace bcs {

Vec3 halfedge_vector(const SurfaceMesh& m, int h) { return m.position(m.head(h)) - m.position(m.tail(h)); }

Vec3 face_normal(const SurfaceMesh& m, int f) {
  const auto& t = m.triangle(f);
  const Vec3 n = (m.position(t[1]) - m.position(t[0])).cross(m.position(t[2]) - m.position(t[0]));
  const double len = n.norm();
  return len > 0 ? Vec3(n / len) : Vec3::Zero();
}

double face_area(const SurfaceMesh& m, int f) {
  const auto& t = m.triangle(f);
  return 0.5 * (m.position(t[1]) - m.position(t[0])).cross(m.position(t[2]) - m.position(t[0])).norm();
}

Vec3 face_centroid(const SurfaceMesh& m, int f) {
  const auto& t = m.triangle(f);
  return (m.position(t[0]) + m.position(t[1]) + m.position(t[2])) / 3.0;
}

double corner_angle(const SurfaceMesh& m, int h) {
  const Vec3 a = halfedge_vector(m, h);
  const Vec3 b = -halfedge_vector(m, SurfaceMesh::prev(h));
  // atan2 of |a x b| and a.b is accurate for angles near 0 and pi, unlike acos.
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

std::vector<double> angle_defects(const SurfaceMesh& m) {
  std::vector<double> sum(m.num_vertices(), 0.0);
  for (int h = 0; h < m.num_halfedges(); ++h) sum[m.tail(h)] += corner_angle(m, h);
  for (int v = 0; v < m.num_vertices(); ++v)
    sum[v] = (m.is_boundary_vertex(v) ? std::numbers::pi : 2 * std::numbers::pi) - sum[v];
  return sum;
}

double angle_defect(const SurfaceMesh& m, int v) {
  double s = 0;
  for (int h : m.outgoing_halfedges(v)) s += corner_angle(m, h);
  return (m.is_boundary_vertex(v) ? std::numbers::pi : 2 * std::numbers::pi) - s;
}

std::vector<Vec3> vertex_normals(const SurfaceMesh& m) {
  std::vector<Vec3> n(m.num_vertices(), Vec3::Zero());
  for (int f = 0; f < m.num_faces(); ++f) {
    const Vec3 fn = face_normal(m, f);
    for (int c = 0; c < 3; ++c) n[m.triangle(f)[c]] += corner_angle(m, SurfaceMesh::halfedge(f, c)) * fn;
  }
  for (auto& v : n) {
    const double len = v.norm();
    if (len > 0) v /= len;
  }
  return n;
}

double bounding_box_diagonal(const std::vector<Vec3>& p) {
  if (p.empty()) return 0;
  Vec3 lo = p[0], hi = p[0];
  for (const auto& x : p) {
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
  return (hi - lo).norm();
}

double mean_edge_length(const SurfaceMesh& m) {
  if (m.num_edges() == 0) return 0;
  double s = 0;
  for (int e = 0; e < m.num_edges(); ++e) s += halfedge_vector(m, m.edge_halfedge(e)).norm();
  return s / m.num_edges();
}

}  // namespace bcs
