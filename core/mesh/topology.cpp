#include "core/mesh/topology.h"

#include <algorithm>
#include <string>

#include "core/common/error.h"
#include "core/mesh/soup_edges.h"

namespace bcs {

std::vector<int> face_components(const SurfaceMesh& m, int* num_components) {
  // Union-find over the faces in face order, each set rooted at its smallest face (the larger
  // root is linked under the smaller, paths halved on the way): the twins of face f lie near
  // it in memory on a mesh with any locality, where a search's frontier would jump about (on
  // million-face covers the search spent most of its time waiting for memory).
  const int nf = m.num_faces();
  std::vector<int> id(nf);
  for (int f = 0; f < nf; ++f) id[f] = f;
  auto root = [&](int f) {
    while (id[f] != f) f = id[f] = id[id[f]];
    return f;
  };
  const std::vector<int>& twin = m.twins();
  for (int f = 0; f < nf; ++f)
    for (int h = 3 * f; h < 3 * f + 3; ++h) {
      const int g = twin[h] < 0 ? f : static_cast<int>(static_cast<unsigned>(twin[h]) / 3u);
      if (g >= f) continue;  // each interior edge once, from its later face
      const int a = root(f), b = root(g);
      if (a != b) id[std::max(a, b)] = std::min(a, b);
    }
  // Every parent is a smaller face, so in face order each face's parent already points at its
  // root; then the roots are numbered in face order (a root comes before the rest of its set).
  for (int f = 0; f < nf; ++f) id[f] = id[id[f]];
  int count = 0;
  for (int f = 0; f < nf; ++f) id[f] = id[f] == f ? count++ : id[id[f]];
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
