#include "core/mesh/surface_mesh.h"

#include <algorithm>
#include <string>

#include "core/common/error.h"

namespace bcs {

namespace {

void check_indices(int num_vertices, const std::vector<std::array<int, 3>>& triangles) {
  for (size_t f = 0; f < triangles.size(); ++f) {
    const auto& t = triangles[f];
    for (int c = 0; c < 3; ++c) {
      if (t[c] < 0 || t[c] >= num_vertices)
        throw MeshError("face " + std::to_string(f) + " refers to vertex " + std::to_string(t[c]) +
                        " but the mesh has " + std::to_string(num_vertices) +
                        " vertices (ids are 0-based)");
    }
    if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0])
      throw MeshError("face " + std::to_string(f) + " uses vertex " +
                      std::to_string(t[0] == t[1] || t[0] == t[2] ? t[0] : t[1]) +
                      " twice: remove degenerate faces first (--remove-degenerate)");
  }
}

}  // namespace

SurfaceMesh SurfaceMesh::from_soup(const TriangleSoup& soup) {
  return from_triangles(soup.positions, soup.triangles);
}

SurfaceMesh SurfaceMesh::from_triangles(std::vector<Vec3> positions,
                                        std::vector<std::array<int, 3>> triangles) {
  const int nv = static_cast<int>(positions.size());
  check_indices(nv, triangles);
  SurfaceMesh m;
  m.positions_ = std::move(positions);
  m.triangles_ = std::move(triangles);
  const int nh = m.num_halfedges();
  m.twin_.assign(nh, -1);

  // Bucket halfedges by their smaller endpoint (counting sort), then pair them inside each
  // bucket by the other endpoint: linear time, no hashing.
  std::vector<int> start(nv + 1, 0);
  for (int h = 0; h < nh; ++h) ++start[std::min(m.tail(h), m.head(h)) + 1];
  for (int v = 0; v < nv; ++v) start[v + 1] += start[v];
  std::vector<int> bucket(nh);
  {
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (int h = 0; h < nh; ++h) bucket[fill[std::min(m.tail(h), m.head(h))]++] = h;
  }
  for (int v = 0; v < nv; ++v) {
    int* b = bucket.data() + start[v];
    int* e = bucket.data() + start[v + 1];
    auto other = [&](int h) { return std::max(m.tail(h), m.head(h)); };
    std::sort(b, e, [&](int x, int y) { return other(x) != other(y) ? other(x) < other(y) : x < y; });
    for (int* p = b; p < e;) {
      int* q = p;
      while (q < e && other(*q) == other(*p)) ++q;
      const long count = q - p;
      if (count > 2)
        throw MeshError("edge " + std::to_string(v) + "-" + std::to_string(other(*p)) + " has " +
                        std::to_string(count) +
                        " faces (a non-manifold edge): branched covers need a manifold surface; "
                        "repair the mesh in a modelling tool");
      if (count == 2) {
        const int h0 = p[0], h1 = p[1];
        if (m.tail(h0) == m.tail(h1))
          throw MeshError("faces " + std::to_string(face_of(h0)) + " and " +
                          std::to_string(face_of(h1)) + " traverse edge " + std::to_string(v) +
                          "-" + std::to_string(other(h0)) +
                          " in the same direction (inconsistent orientation); add --orient");
        m.twin_[h0] = h1;
        m.twin_[h1] = h0;
      }
      p = q;
    }
  }
  m.finish_connectivity();
  return m;
}

SurfaceMesh SurfaceMesh::from_gluing(std::vector<Vec3> positions,
                                     std::vector<std::array<int, 3>> triangles,
                                     std::vector<int> twin, bool check_gluing) {
  const int nv = static_cast<int>(positions.size());
  check_indices(nv, triangles);
  SurfaceMesh m;
  m.positions_ = std::move(positions);
  m.triangles_ = std::move(triangles);
  if (twin.size() != static_cast<size_t>(m.num_halfedges()))
    throw MeshError("gluing has " + std::to_string(twin.size()) + " entries for " +
                    std::to_string(m.num_halfedges()) + " halfedges");
  m.twin_ = std::move(twin);
  const int nh = m.num_halfedges();
  for (int h = 0; h < nh; ++h) {
    const int t = m.twin_[h];
    if (t >= nh) throw MeshError("gluing of halfedge " + std::to_string(h) + " refers to a halfedge that does not exist");
    if (t < 0 || !check_gluing) continue;
    if (t == h || m.twin_[t] != h || m.tail(t) != m.head(h) || m.head(t) != m.tail(h))
      throw MeshError("gluing of halfedge " + std::to_string(h) +
                      " is not a mutual, opposite pairing of the same two vertices");
  }
  m.finish_connectivity();
  return m;
}

void SurfaceMesh::finish_connectivity() {
  const int nh = num_halfedges();
  edge_of_.assign(nh, -1);
  edge_halfedge_.clear();
  edge_halfedge_.reserve(nh / 2 + 1);
  for (int h = 0; h < nh; ++h) {
    const int t = twin_[h];
    if (t < 0 || h < t) {
      edge_of_[h] = static_cast<int>(edge_halfedge_.size());
      if (t >= 0) edge_of_[t] = edge_of_[h];
      edge_halfedge_.push_back(h);
    }
  }
  vertex_halfedge_.assign(num_vertices(), -1);
  for (int h = 0; h < nh; ++h) {
    int& vh = vertex_halfedge_[tail(h)];
    if (vh < 0 || (twin_[h] < 0 && twin_[vh] >= 0)) vh = h;
  }
}

bool SurfaceMesh::is_boundary_vertex(int v) const {
  const int h = vertex_halfedge_[v];
  return h >= 0 && twin_[h] < 0;
}

std::vector<int> SurfaceMesh::outgoing_halfedges(int v) const {
  std::vector<int> out;
  const int h0 = vertex_halfedge_[v];
  if (h0 < 0) return out;
  int h = h0;
  do {
    out.push_back(h);
    h = rotate_ccw(h);
  } while (h >= 0 && h != h0 && static_cast<int>(out.size()) <= num_halfedges());
  return out;
}

TriangleSoup SurfaceMesh::to_soup() const {
  TriangleSoup s;
  s.positions = positions_;
  s.triangles = triangles_;
  return s;
}

}  // namespace bcs
