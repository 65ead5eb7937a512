#include <map>

#include "core/common/plural.h"
#include "core/mesh/repair/repair.h"
#include "core/mesh/soup_edges.h"

namespace bcs {

RepairReport fill_holes(TriangleSoup& s) {
  const SoupEdges se = build_soup_edges(s);
  // Boundary halfedges (edges with one face), by tail vertex.
  std::multimap<int, int> out;
  int boundary = 0;
  for (int e = 0; e < se.num_edges(); ++e)
    if (se.num_faces_on(e) == 1) {
      const int h = *se.begin(e);
      out.emplace(soup_tail(s, h), h);
      ++boundary;
    }
  int filled = 0, untraced = 0, untraced_edges = 0, added_faces = 0, added_vertices = 0;
  while (!out.empty()) {
    // Trace: from a boundary halfedge a->b continue with one leaving b.
    std::vector<int> loop{out.begin()->second};
    const int start = out.begin()->first;
    out.erase(out.begin());
    bool closed = false;
    while (true) {
      const int head = soup_head(s, loop.back());
      if (head == start) {
        closed = true;
        break;
      }
      auto it = out.find(head);
      if (it == out.end()) break;
      loop.push_back(it->second);
      out.erase(it);
    }
    if (!closed) {
      ++untraced;
      untraced_edges += static_cast<int>(loop.size());
      continue;
    }
    ++filled;
    if (loop.size() == 3) {
      // Reverse of a->b->c->a.
      s.triangles.push_back({soup_tail(s, loop[0]), soup_tail(s, loop[2]), soup_tail(s, loop[1])});
      ++added_faces;
      continue;
    }
    Vec3 centre = Vec3::Zero();
    for (int h : loop) centre += s.positions[soup_tail(s, h)];
    s.positions.push_back(centre / static_cast<double>(loop.size()));
    const int c = static_cast<int>(s.positions.size()) - 1;
    ++added_vertices;
    for (int h : loop) s.triangles.push_back({soup_head(s, h), soup_tail(s, h), c});
    added_faces += static_cast<int>(loop.size());
  }
  RepairReport r{"fill-holes", filled, false, ""};
  r.message = "fill-holes: closed " + count_noun(filled, "boundary loop", "boundary loops") + " (" +
              count_noun(boundary - untraced_edges, "edge", "edges") + ") with " + count_noun(added_faces, "face", "faces") +
              " and " + count_noun(added_vertices, "new vertex", "new vertices") + " (appended)";
  if (untraced)
    r.message += "; " + count_noun(untraced_edges, "boundary edge", "boundary edges") + " in " +
                 count_noun(untraced, "piece", "pieces") +
                 " could not be traced (inconsistent orientation: add --orient; a non-orientable surface "
                 "cannot be closed this way)";
  return r;
}

}  // namespace bcs
