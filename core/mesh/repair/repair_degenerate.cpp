#include <algorithm>
#include <set>

#include "core/mesh/repair/repair.h"
#include "core/mesh/repair/validate.h"
#include "core/mesh/soup_edges.h"

namespace bcs {

namespace {

// Vertices adjacent to v through proper faces.
std::set<int> neighbours(const TriangleSoup& s, const std::vector<std::vector<int>>& faces_of, int v) {
  std::set<int> n;
  for (int f : faces_of[v])
    for (int w : s.triangles[f])
      if (w != v) n.insert(w);
  return n;
}

bool has_edge(const TriangleSoup& s, const std::vector<std::vector<int>>& faces_of, int a, int b) {
  for (int f : faces_of[a])
    for (int w : s.triangles[f])
      if (w == b) return true;
  return false;
}

}  // namespace

RepairReport remove_degenerate_faces(TriangleSoup& s) {
  const int nv = static_cast<int>(s.positions.size());
  int removed = 0, collapsed = 0, flipped = 0;
  // A few passes: each fix changes the neighbourhood, so a pass touches a vertex once.
  for (int pass = 0; pass < 8; ++pass) {
    const std::vector<bool> degenerate = degenerate_face_mask(s);
    const SoupEdges se = build_soup_edges(s);
    std::vector<std::vector<int>> faces_of(nv);
    for (int f = 0; f < static_cast<int>(s.triangles.size()); ++f)
      if (is_proper_face(s.triangles[f], nv))
        for (int v : s.triangles[f]) faces_of[v].push_back(f);
    std::vector<bool> touched(nv, false), drop(s.triangles.size(), false);
    bool changed = false;
    for (int f = 0; f < static_cast<int>(s.triangles.size()); ++f) {
      if (!degenerate[f] || drop[f]) continue;
      const auto t = s.triangles[f];
      if (!is_proper_face(t, nv)) {  // a repeated id: not part of any surface
        drop[f] = true;
        ++removed;
        changed = true;
        continue;
      }
      if (touched[t[0]] || touched[t[1]] || touched[t[2]]) continue;
      // Corner c opposite edge (t[c+1], t[c+2]).
      double len[3];
      for (int c = 0; c < 3; ++c) len[c] = (s.positions[t[(c + 1) % 3]] - s.positions[t[(c + 2) % 3]]).norm();
      const int shortest = static_cast<int>(std::min_element(len, len + 3) - len);
      const int longest = static_cast<int>(std::max_element(len, len + 3) - len);
      const int he_short = 3 * f + (shortest + 1) % 3, he_long = 3 * f + (longest + 1) % 3;
      if (len[shortest] <= 1e-3 * len[longest]) {
        // Needle: collapse u <- w when u and w share exactly the vertices opposite uw.
        const int e = se.edge_of[he_short];
        if (se.num_faces_on(e) > 2) continue;
        const int u = t[(shortest + 1) % 3], w = t[(shortest + 2) % 3];
        std::set<int> opposite;
        for (const int* h = se.begin(e); h != se.end(e); ++h)
          for (int x : s.triangles[*h / 3])
            if (x != u && x != w) opposite.insert(x);
        const auto nu = neighbours(s, faces_of, u), nw = neighbours(s, faces_of, w);
        std::set<int> common;
        std::set_intersection(nu.begin(), nu.end(), nw.begin(), nw.end(), std::inserter(common, common.end()));
        if (common != opposite) continue;
        for (int g : faces_of[w]) {
          for (int& x : s.triangles[g])
            if (x == w) x = u;
          if (!is_proper_face(s.triangles[g], nv)) drop[g] = true;
        }
        for (int g : faces_of[u])
          for (int x : s.triangles[g]) touched[x] = true;
        for (int g : faces_of[w])
          for (int x : s.triangles[g]) touched[x] = true;
        ++collapsed;
        changed = true;
      } else {
        // Cap: flip the longest edge a-b (opposite c) with the face b-a-d across it.
        const int e = se.edge_of[he_long];
        if (se.num_faces_on(e) != 2) continue;
        const int g = se.begin(e)[0] / 3 == f ? se.begin(e)[1] / 3 : se.begin(e)[0] / 3;
        const int a = t[(longest + 1) % 3], b = t[(longest + 2) % 3], c = t[longest];
        int d = -1;
        for (int x : s.triangles[g])
          if (x != a && x != b) d = x;
        if (d < 0 || touched[d] || has_edge(s, faces_of, c, d)) continue;
        // The other face must run b->a for a consistent flip.
        const auto& tg = s.triangles[g];
        bool runs_ba = false;
        for (int k = 0; k < 3; ++k) runs_ba = runs_ba || (tg[k] == b && tg[(k + 1) % 3] == a);
        if (!runs_ba) continue;
        s.triangles[f] = {c, a, d};
        s.triangles[g] = {d, b, c};
        for (int x : {a, b, c, d}) touched[x] = true;
        ++flipped;
        changed = true;
      }
    }
    if (!changed) break;
    std::vector<std::array<int, 3>> kept;
    for (size_t f = 0; f < s.triangles.size(); ++f)
      if (!drop[f]) kept.push_back(s.triangles[f]);
    s.triangles = std::move(kept);
  }
  int left = 0;
  for (bool d : degenerate_face_mask(s)) left += d ? 1 : 0;
  RepairReport r{"remove-degenerate", removed + collapsed + flipped, false, ""};
  r.message = "remove-degenerate: removed " + std::to_string(removed) + " faces with a repeated vertex, collapsed " +
              std::to_string(collapsed) + " needle edges (removing their faces; the collapsed vertices become unused, ids kept), flipped " +
              std::to_string(flipped) + " cap edges";
  if (left) r.message += "; " + std::to_string(left) + " degenerate faces left (fixing them would break the manifold)";
  return r;
}

}  // namespace bcs
