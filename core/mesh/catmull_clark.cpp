#include "core/mesh/catmull_clark.h"

#include <algorithm>
#include <cstdint>
#include <unordered_map>

#include "core/common/error.h"

namespace bcs {

QuadMesh catmull_clark(const QuadMesh& m) {
  const int nv = static_cast<int>(m.positions.size());
  const int nq = static_cast<int>(m.quads.size());
  // Edges by vertex pair, with their two quads.
  std::unordered_map<std::uint64_t, int> edge_id;
  edge_id.reserve(2 * static_cast<size_t>(nq));
  std::vector<std::array<int, 2>> edge_verts, edge_quads;
  std::vector<std::array<int, 4>> quad_edges(nq);
  for (int q = 0; q < nq; ++q)
    for (int c = 0; c < 4; ++c) {
      const int a = m.quads[q][c], b = m.quads[q][(c + 1) % 4];
      const std::uint64_t key = (static_cast<std::uint64_t>(std::min(a, b)) << 32) | std::max(a, b);
      auto [it, fresh] = edge_id.emplace(key, static_cast<int>(edge_verts.size()));
      if (fresh) {
        edge_verts.push_back({a, b});
        edge_quads.push_back({q, -1});
      } else {
        if (edge_quads[it->second][1] >= 0) throw InternalError("Catmull-Clark: an edge with more than two quads");
        edge_quads[it->second][1] = q;
      }
      quad_edges[q][c] = it->second;
    }
  const int ne = static_cast<int>(edge_verts.size());
  for (const auto& eq : edge_quads)
    if (eq[1] < 0) throw InternalError("Catmull-Clark: the control mesh is not closed");

  std::vector<Vec3> face_pt(nq);
  for (int q = 0; q < nq; ++q) {
    Vec3 s = Vec3::Zero();
    for (int v : m.quads[q]) s += m.positions[v];
    face_pt[q] = s / 4.0;
  }
  std::vector<Vec3> edge_pt(ne);
  for (int e = 0; e < ne; ++e)
    edge_pt[e] = (m.positions[edge_verts[e][0]] + m.positions[edge_verts[e][1]] + face_pt[edge_quads[e][0]] +
                  face_pt[edge_quads[e][1]]) / 4.0;
  // Vertex points: (Q + 2R + (n - 3) S) / n with Q the mean of adjacent face points, R the
  // mean of incident edge midpoints, n the valence.
  std::vector<Vec3> q_sum(nv, Vec3::Zero()), r_sum(nv, Vec3::Zero());
  std::vector<int> valence(nv, 0), face_count(nv, 0);
  for (int q = 0; q < nq; ++q)
    for (int v : m.quads[q]) {
      q_sum[v] += face_pt[q];
      ++face_count[v];
    }
  for (int e = 0; e < ne; ++e) {
    const Vec3 mid = 0.5 * (m.positions[edge_verts[e][0]] + m.positions[edge_verts[e][1]]);
    for (int v : edge_verts[e]) {
      r_sum[v] += mid;
      ++valence[v];
    }
  }
  QuadMesh out;
  out.positions.resize(nv + ne + nq);
  for (int v = 0; v < nv; ++v) {
    const int n = valence[v];
    out.positions[v] = n == 0 ? m.positions[v]
                              : Vec3((q_sum[v] / face_count[v] + 2.0 * r_sum[v] / n + (n - 3.0) * m.positions[v]) / n);
  }
  for (int e = 0; e < ne; ++e) out.positions[nv + e] = edge_pt[e];
  for (int q = 0; q < nq; ++q) out.positions[nv + ne + q] = face_pt[q];
  out.quads.reserve(4 * static_cast<size_t>(nq));
  for (int q = 0; q < nq; ++q) {
    const int fp = nv + ne + q;
    for (int c = 0; c < 4; ++c) {
      const int e_out = nv + quad_edges[q][c], e_in = nv + quad_edges[q][(c + 3) % 4];
      out.quads.push_back({m.quads[q][c], e_out, fp, e_in});
    }
  }
  return out;
}

TriangleSoup triangulate_quads(const QuadMesh& m) {
  TriangleSoup s;
  s.positions = m.positions;
  s.triangles.reserve(2 * m.quads.size());
  for (const auto& q : m.quads) {
    const auto& p = m.positions;
    if ((p[q[0]] - p[q[2]]).squaredNorm() <= (p[q[1]] - p[q[3]]).squaredNorm()) {
      s.triangles.push_back({q[0], q[1], q[2]});
      s.triangles.push_back({q[0], q[2], q[3]});
    } else {
      s.triangles.push_back({q[0], q[1], q[3]});
      s.triangles.push_back({q[1], q[2], q[3]});
    }
  }
  return s;
}

}  // namespace bcs
