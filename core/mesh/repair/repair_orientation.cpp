#include <deque>

#include "core/mesh/repair/repair.h"
#include "core/mesh/soup_edges.h"

namespace bcs {

RepairReport orient_faces(TriangleSoup& s) {
  const int nf = static_cast<int>(s.triangles.size());
  const SoupEdges se = build_soup_edges(s);
  // Neighbours across two-face edges, with whether they traverse the edge the same way.
  std::vector<std::vector<std::pair<int, bool>>> nb(nf);
  std::vector<bool> open_face(nf, false);
  for (int e = 0; e < se.num_edges(); ++e) {
    if (se.num_faces_on(e) != 2) {
      for (const int* h = se.begin(e); h != se.end(e); ++h) open_face[*h / 3] = true;
      continue;
    }
    const int h0 = se.begin(e)[0], h1 = se.begin(e)[1];
    const bool same = soup_tail(s, h0) == soup_tail(s, h1);
    nb[h0 / 3].emplace_back(h1 / 3, same);
    nb[h1 / 3].emplace_back(h0 / 3, same);
  }
  std::vector<int> sign(nf, 0);
  int flipped = 0, components = 0, non_orientable = 0, turned_outward = 0;
  const int nv = static_cast<int>(s.positions.size());
  for (int f0 = 0; f0 < nf; ++f0) {
    if (sign[f0] != 0 || !is_proper_face(s.triangles[f0], nv)) continue;
    ++components;
    std::vector<int> members{f0};
    sign[f0] = 1;
    bool orientable = true, closed = true;
    std::deque<int> queue{f0};
    while (!queue.empty()) {
      const int f = queue.front();
      queue.pop_front();
      closed = closed && !open_face[f];
      for (const auto& [g, same] : nb[f]) {
        const int want = same ? -sign[f] : sign[f];
        if (sign[g] == 0) {
          sign[g] = want;
          members.push_back(g);
          queue.push_back(g);
        } else if (sign[g] != want) {
          orientable = false;
        }
      }
    }
    if (!orientable) {
      ++non_orientable;
      continue;
    }
    // Signed volume after the flips decides outward for a closed component.
    double volume = 0;
    for (int f : members) {
      const auto& t = s.triangles[f];
      volume += sign[f] * s.positions[t[0]].dot(s.positions[t[1]].cross(s.positions[t[2]]));
    }
    const bool inward = closed && volume < 0;
    if (inward) ++turned_outward;
    for (int f : members)
      if ((sign[f] < 0) != inward) {
        std::swap(s.triangles[f][1], s.triangles[f][2]);
        ++flipped;
      }
  }
  RepairReport r{"orient", flipped, false, ""};
  r.message = "orient: flipped " + std::to_string(flipped) + " of " + std::to_string(nf) + " faces (" +
              std::to_string(components) + " component" + (components == 1 ? "" : "s") +
              (turned_outward ? ", " + std::to_string(turned_outward) + " turned outward" : "") + ")";
  if (non_orientable)
    r.message += "; " + std::to_string(non_orientable) +
                 " non-orientable component" + (non_orientable == 1 ? " was" : "s were") + " left as it is";
  return r;
}

}  // namespace bcs
