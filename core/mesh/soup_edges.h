#pragma once
// Edge table of a TriangleSoup that may be non-manifold, open or inconsistently oriented:
// the connectivity validation and repairs reason about before a SurfaceMesh can exist.
//
// Only "proper" faces take part: three in-range, distinct vertex ids. Corner halfedge
// 3f+i runs from triangle(f)[i] to triangle(f)[(i+1)%3], as in SurfaceMesh. Edges are the
// distinct unordered vertex pairs of proper faces, numbered by (min, max) vertex id; each
// lists the halfedges (of any faces, in any direction) that lie on it.
#include <array>
#include <vector>

#include "core/mesh/triangle_soup.h"

namespace bcs {

bool is_proper_face(const std::array<int, 3>& t, int num_vertices);

struct SoupEdges {
  std::vector<int> edge_of;                      // per halfedge 3f+i; -1 for improper faces
  std::vector<std::array<int, 2>> vertices;      // per edge: (smaller id, larger id)
  std::vector<int> first;                        // CSR: halfedges of e are
  std::vector<int> halfedges;                    //   halfedges[first[e] .. first[e+1])

  int num_edges() const { return static_cast<int>(vertices.size()); }
  int num_faces_on(int e) const { return first[e + 1] - first[e]; }
  const int* begin(int e) const { return halfedges.data() + first[e]; }
  const int* end(int e) const { return halfedges.data() + first[e + 1]; }
};

SoupEdges build_soup_edges(const TriangleSoup& soup);

inline int soup_tail(const TriangleSoup& s, int h) { return s.triangles[h / 3][h % 3]; }
inline int soup_head(const TriangleSoup& s, int h) { return s.triangles[h / 3][(h % 3 + 1) % 3]; }

// A plain union-find (path halving, union by size) over 0..n-1.
class UnionFind {
 public:
  explicit UnionFind(int n);
  int find(int x);
  bool unite(int a, int b);  // false when already joined
  int size_of(int x) { return size_[find(x)]; }

 private:
  std::vector<int> parent_, size_;
};

}  // namespace bcs
