// The two repairs that renumber vertices: dropping unused ones, keeping one component.
#include <algorithm>

#include "core/mesh/repair/repair.h"
#include "core/mesh/soup_edges.h"

namespace bcs {

namespace {

// Keeps only vertices some face uses, in order; returns how many were dropped.
int compact_vertices(TriangleSoup& s) {
  const int nv = static_cast<int>(s.positions.size());
  std::vector<int> new_id(nv, -1);
  for (const auto& t : s.triangles)
    for (int v : t)
      if (v >= 0 && v < nv) new_id[v] = 0;
  int next = 0;
  std::vector<Vec3> kept;
  for (int v = 0; v < nv; ++v)
    if (new_id[v] == 0) {
      new_id[v] = next++;
      kept.push_back(s.positions[v]);
    }
  for (auto& t : s.triangles)
    for (int& v : t)
      if (v >= 0 && v < nv) v = new_id[v];
  s.positions = std::move(kept);
  return nv - next;
}

}  // namespace

RepairReport drop_unused_vertices(TriangleSoup& s) {
  const int dropped = compact_vertices(s);
  RepairReport r{"drop-unused", dropped, dropped > 0, ""};
  r.message = "drop-unused: removed " + std::to_string(dropped) + " unused vertices" +
              (dropped ? "; vertex ids RENUMBERED (the repaired mesh written with --out carries the new ids)" : "");
  return r;
}

RepairReport keep_largest_component(TriangleSoup& s) {
  const int nf = static_cast<int>(s.triangles.size());
  const SoupEdges se = build_soup_edges(s);
  UnionFind uf(nf);
  for (int e = 0; e < se.num_edges(); ++e)
    for (const int* h = se.begin(e) + 1; h != se.end(e); ++h) uf.unite(*se.begin(e) / 3, *h / 3);
  const int nv = static_cast<int>(s.positions.size());
  int best = -1, components = 0;
  for (int f = 0; f < nf; ++f) {
    if (!is_proper_face(s.triangles[f], nv) || uf.find(f) != f) continue;
    ++components;
    if (best < 0 || uf.size_of(f) > uf.size_of(best)) best = f;
  }
  RepairReport r{"largest-component", 0, false, ""};
  if (components <= 1) {
    r.message = "largest-component: the mesh has " + std::to_string(components) + " component; nothing removed";
    return r;
  }
  std::vector<std::array<int, 3>> kept;
  for (int f = 0; f < nf; ++f)
    if (is_proper_face(s.triangles[f], nv) && uf.find(f) == uf.find(best)) kept.push_back(s.triangles[f]);
  const int removed_faces = nf - static_cast<int>(kept.size());
  s.triangles = std::move(kept);
  const int removed_vertices = compact_vertices(s);
  r.changed = components - 1;
  r.renumbered = true;
  r.message = "largest-component: kept 1 of " + std::to_string(components) + " components (" +
              std::to_string(s.triangles.size()) + " faces), removed " + std::to_string(removed_faces) +
              " faces and " + std::to_string(removed_vertices) +
              " vertices; vertex and face ids RENUMBERED (the repaired mesh written with --out carries the new ids)";
  return r;
}

}  // namespace bcs
