#include "core/mesh/topology.h"

#include <algorithm>
#include <string>

#include "core/common/error.h"
#include "core/mesh/soup_edges.h"

namespace bcs {

std::vector<int> face_components(const SurfaceMesh& m, int* num_components) {
  // A search from each face not reached yet, in face order: components are numbered by their
  // smallest face, and each face is visited once (a union-find over the halfedges cost
  // several times more on million-face covers).
  std::vector<int> id(m.num_faces(), -1), stack;
  int count = 0;
  for (int f0 = 0; f0 < m.num_faces(); ++f0) {
    if (id[f0] >= 0) continue;
    id[f0] = count;
    stack.push_back(f0);
    while (!stack.empty()) {
      const int f = stack.back();
      stack.pop_back();
      for (int c = 0; c < 3; ++c) {
        const int t = m.twin(SurfaceMesh::halfedge(f, c));
        if (t < 0) continue;
        const int g = SurfaceMesh::face_of(t);
        if (id[g] < 0) {
          id[g] = count;
          stack.push_back(g);
        }
      }
    }
    ++count;
  }
  if (num_components) *num_components = count;
  return id;
}

int count_components(const SurfaceMesh& m) {
  int n = 0;
  face_components(m, &n);
  return n;
}

std::vector<std::vector<int>> boundary_loops(const SurfaceMesh& m) {
  std::vector<std::vector<int>> loops;
  std::vector<bool> seen(m.num_halfedges(), false);
  for (int h0 = 0; h0 < m.num_halfedges(); ++h0) {
    if (m.twin(h0) >= 0 || seen[h0]) continue;
    std::vector<int> loop;
    int h = h0;
    while (!seen[h]) {
      seen[h] = true;
      loop.push_back(h);
      // Turn clockwise about head(h) from the next halfedge of its face until the boundary.
      int g = SurfaceMesh::next(h);
      for (int guard = 0; m.twin(g) >= 0 && guard <= m.num_halfedges(); ++guard) g = SurfaceMesh::next(m.twin(g));
      if (m.twin(g) >= 0) throw InternalError("boundary loop tracing did not reach the boundary");
      h = g;
    }
    loops.push_back(std::move(loop));
  }
  return loops;
}

std::vector<ComponentTopology> component_topology(const SurfaceMesh& m) {
  int n = 0;
  const std::vector<int> comp = face_components(m, &n);
  std::vector<ComponentTopology> out(n);
  for (int f = 0; f < m.num_faces(); ++f) ++out[comp[f]].faces;
  for (int e = 0; e < m.num_edges(); ++e) ++out[comp[SurfaceMesh::face_of(m.edge_halfedge(e))]].edges;
  for (const auto& loop : boundary_loops(m)) ++out[comp[SurfaceMesh::face_of(loop[0])]].boundary_loops;
  // A vertex counts once per component it touches.
  std::vector<std::pair<int, int>> vc;
  vc.reserve(m.num_halfedges());
  for (int h = 0; h < m.num_halfedges(); ++h) vc.emplace_back(comp[SurfaceMesh::face_of(h)], m.tail(h));
  std::sort(vc.begin(), vc.end());
  vc.erase(std::unique(vc.begin(), vc.end()), vc.end());
  for (const auto& [c, v] : vc) ++out[c].vertices;
  for (auto& c : out) {
    c.chi = c.vertices - c.edges + c.faces;
    c.genus = (2 - c.chi - c.boundary_loops) / 2;
  }
  return out;
}

int closed_genus(const SurfaceMesh& m) {
  const auto comps = component_topology(m);
  if (comps.size() != 1)
    throw MeshError("mesh has " + std::to_string(comps.size()) +
                    " components: genus needs one connected surface; add --largest-component");
  if (comps[0].boundary_loops > 0)
    throw MeshError("mesh has " + std::to_string(comps[0].boundary_loops) +
                    " boundary loops: genus of a closed surface needs no boundary; add --fill-holes");
  return comps[0].genus;
}

}  // namespace bcs
