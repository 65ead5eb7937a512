#include "core/mesh/split_edges.h"

namespace bcs {

EdgeSplitResult split_edges(const SurfaceMesh& mesh, const std::vector<int>& edges) {
  EdgeSplitResult r;
  r.soup.positions = mesh.positions();
  std::vector<int>& midpoint = r.midpoint;
  midpoint.assign(mesh.num_edges(), -1);
  for (int e : edges) {
    if (midpoint[e] >= 0) continue;
    const int h = mesh.edge_halfedge(e);
    midpoint[e] = static_cast<int>(r.soup.positions.size());
    r.soup.positions.push_back(0.5 * (mesh.position(mesh.tail(h)) + mesh.position(mesh.head(h))));
  }
  r.vertices_added = static_cast<int>(r.soup.positions.size()) - mesh.num_vertices();
  const int nf = mesh.num_faces();
  r.soup.triangles = mesh.triangles();
  r.parent_face.resize(nf);
  for (int f = 0; f < nf; ++f) r.parent_face[f] = f;
  const auto& P = r.soup.positions;
  auto emit = [&](int f, bool& first, std::array<int, 3> t) {
    if (first) {
      r.soup.triangles[f] = t;
      first = false;
    } else {
      r.soup.triangles.push_back(t);
      r.parent_face.push_back(f);
    }
  };
  for (int f = 0; f < nf; ++f) {
    const auto& t = mesh.triangle(f);
    int mid[3];
    int count = 0;
    for (int c = 0; c < 3; ++c) {
      mid[c] = midpoint[mesh.edge(SurfaceMesh::halfedge(f, c))];  // on edge corner c -> c+1
      count += mid[c] >= 0;
    }
    if (count == 0) continue;
    bool first = true;
    if (count == 3) {
      emit(f, first, {t[0], mid[0], mid[2]});
      emit(f, first, {t[1], mid[1], mid[0]});
      emit(f, first, {t[2], mid[2], mid[1]});
      emit(f, first, {mid[0], mid[1], mid[2]});
    } else if (count == 1) {
      int c = mid[0] >= 0 ? 0 : mid[1] >= 0 ? 1 : 2;
      const int a = t[c], b = t[(c + 1) % 3], o = t[(c + 2) % 3], m = mid[c];
      emit(f, first, {a, m, o});
      emit(f, first, {m, b, o});
    } else {
      // Two split edges: c is the unsplit one; the corner opposite... rotate so edges c+1 and
      // c+2 are split: corners a=t[c], b=t[c+1], o=t[c+2]; midpoints mb on b-o, ma on o-a.
      int c = mid[0] < 0 ? 0 : mid[1] < 0 ? 1 : 2;
      const int a = t[c], b = t[(c + 1) % 3], o = t[(c + 2) % 3];
      const int mb = mid[(c + 1) % 3], ma = mid[(c + 2) % 3];
      emit(f, first, {mb, o, ma});
      // Quad a, b, mb, ma: split by its shorter diagonal.
      if ((P[a] - P[mb]).squaredNorm() <= (P[b] - P[ma]).squaredNorm()) {
        emit(f, first, {a, b, mb});
        emit(f, first, {a, mb, ma});
      } else {
        emit(f, first, {a, b, ma});
        emit(f, first, {b, mb, ma});
      }
    }
  }
  r.faces_added = static_cast<int>(r.soup.triangles.size()) - nf;
  return r;
}

}  // namespace bcs
