#include "core/mesh/homology.h"

#include <algorithm>
#include <deque>
#include <limits>
#include <queue>
#include <string>

#include "core/common/error.h"
#include "core/mesh/soup_edges.h"  // UnionFind
#include "core/mesh/topology.h"

namespace bcs {

namespace {

// Path in a rooted tree between a and b, as the "up" steps from a to the common ancestor
// followed by the reversed "up" steps of b: up[x] is the step from x to its parent.
template <class Parent>
void tree_path(int a, int b, const std::vector<int>& depth, Parent parent, std::vector<int>& from_a,
               std::vector<int>& from_b) {
  from_a.clear();
  from_b.clear();
  while (depth[a] > depth[b]) { from_a.push_back(a); a = parent(a); }
  while (depth[b] > depth[a]) { from_b.push_back(b); b = parent(b); }
  while (a != b) {
    from_a.push_back(a);
    a = parent(a);
    from_b.push_back(b);
    b = parent(b);
  }
}

// The cotree C: a shortest-path tree of the faces (centroid distances) from the root face;
// up[f] has face f and crosses into its parent.
struct FaceTree {
  std::vector<Vec3> centroid;
  std::vector<int> up, depth;
  std::vector<double> dist;
  std::vector<bool> has_edge;  // per edge: crossed by the tree
  double crossing(const SurfaceMesh& m, int h) const {
    return (centroid[SurfaceMesh::face_of(h)] - centroid[SurfaceMesh::face_of(m.twin(h))]).norm();
  }
};

FaceTree dual_cotree(const SurfaceMesh& m, int root_face) {
  const int nf = m.num_faces();
  FaceTree C;
  C.centroid.resize(nf);
  for (int f = 0; f < nf; ++f)
    C.centroid[f] = (m.position(m.triangle(f)[0]) + m.position(m.triangle(f)[1]) + m.position(m.triangle(f)[2])) / 3.0;
  C.up.assign(nf, -1);
  C.depth.assign(nf, -1);
  C.dist.assign(nf, std::numeric_limits<double>::infinity());
  std::vector<bool> done(nf, false);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> heap;
  C.dist[root_face] = 0;
  C.depth[root_face] = 0;
  heap.push({0.0, root_face});
  while (!heap.empty()) {
    const int f = heap.top().second;
    heap.pop();
    if (done[f]) continue;
    done[f] = true;
    if (C.up[f] >= 0) C.depth[f] = C.depth[SurfaceMesh::face_of(m.twin(C.up[f]))] + 1;
    for (int c = 0; c < 3; ++c) {
      const int h = SurfaceMesh::halfedge(f, c), g = SurfaceMesh::face_of(m.twin(h));
      const double d = C.dist[f] + C.crossing(m, h);
      if (!done[g] && d < C.dist[g]) {
        C.dist[g] = d;
        C.up[g] = m.twin(h);
        heap.push({d, g});
      }
    }
  }
  C.has_edge.assign(m.num_edges(), false);
  for (int f = 0; f < nf; ++f)
    if (C.up[f] >= 0) C.has_edge[m.edge(C.up[f])] = true;
  return C;
}

// The tree T: a maximum spanning tree of the edges C does not cross, weighted by the length of
// the dual loop each would close, so the leftover edges close the shortest dual loops
// (Erickson & Whittlesey's greedy system, on the dual). up[v] runs from v to its parent;
// depth is -1 at unused vertices.
struct VertexTree {
  std::vector<int> up, depth;
  std::vector<bool> has_edge;
};

VertexTree primal_tree(const SurfaceMesh& m, const FaceTree& C, int root_vertex) {
  const int nv = m.num_vertices(), nh = m.num_halfedges();
  // Vertex adjacency over all halfedges (a pinch vertex has several fans).
  std::vector<int> first(nv + 1, 0), out(nh);
  for (int h = 0; h < nh; ++h) ++first[m.tail(h) + 1];
  for (int v = 0; v < nv; ++v) first[v + 1] += first[v];
  std::vector<int> fill(first.begin(), first.end() - 1);
  for (int h = 0; h < nh; ++h) out[fill[m.tail(h)]++] = h;
  if (first[root_vertex] == first[root_vertex + 1]) throw Error("homology root vertex is unused");

  std::vector<std::pair<double, int>> candidates;
  for (int e = 0; e < m.num_edges(); ++e) {
    if (C.has_edge[e]) continue;
    const int h = m.edge_halfedge(e);
    candidates.emplace_back(C.dist[SurfaceMesh::face_of(h)] + C.dist[SurfaceMesh::face_of(m.twin(h))] + C.crossing(m, h), e);
  }
  std::sort(candidates.begin(), candidates.end(), std::greater<>());
  VertexTree T;
  T.has_edge.assign(m.num_edges(), false);
  UnionFind uf(nv);
  for (const auto& [w, e] : candidates) {
    const int h = m.edge_halfedge(e);
    if (uf.unite(m.tail(h), m.head(h))) T.has_edge[e] = true;
  }
  T.up.assign(nv, -1);
  T.depth.assign(nv, -1);
  std::deque<int> queue{root_vertex};
  T.depth[root_vertex] = 0;
  while (!queue.empty()) {
    const int v = queue.front();
    queue.pop_front();
    for (int i = first[v]; i < first[v + 1]; ++i) {
      const int h = out[i], w = m.head(h);
      if (!T.has_edge[m.edge(h)] || T.depth[w] >= 0) continue;
      T.depth[w] = T.depth[v] + 1;
      T.up[w] = m.twin(h);
      queue.push_back(w);
    }
  }
  return T;
}

// One generator per edge in neither tree: the dual loop crosses it and returns through C, the
// primal loop runs along it and returns through T.
HomologyBasis generators_of(const SurfaceMesh& m, const FaceTree& C, const VertexTree& T) {
  HomologyBasis basis;
  std::vector<int> pa, pb;
  for (int e = 0; e < m.num_edges(); ++e) {
    if (T.has_edge[e] || C.has_edge[e]) continue;
    const int h = m.edge_halfedge(e);
    basis.generator_edges.push_back(e);
    // Dual: cross h from f1 into f2, then through C from f2 back to f1.
    DualLoop d;
    d.halfedges.push_back(h);
    const int f1 = SurfaceMesh::face_of(h), f2 = SurfaceMesh::face_of(m.twin(h));
    tree_path(f2, f1, C.depth, [&](int f) { return SurfaceMesh::face_of(m.twin(C.up[f])); }, pa, pb);
    for (int f : pa) d.halfedges.push_back(C.up[f]);
    for (auto it = pb.rbegin(); it != pb.rend(); ++it) d.halfedges.push_back(m.twin(C.up[*it]));
    basis.dual_loops.push_back(std::move(d));
    // Primal: along h from u to w, then through T from w back to u.
    std::vector<int> p{h};
    tree_path(m.head(h), m.tail(h), T.depth, [&](int v) { return m.head(T.up[v]); }, pa, pb);
    for (int v : pa) p.push_back(T.up[v]);
    for (auto it = pb.rbegin(); it != pb.rend(); ++it) p.push_back(m.twin(T.up[*it]));
    basis.primal_loops.push_back(std::move(p));
  }
  return basis;
}

}  // namespace

struct SteppedHomology::Impl {
  const SurfaceMesh& m;
  int root_vertex, root_face, piece = 0;
  FaceTree C;
  VertexTree T;
  HomologyBasis basis;
};

SteppedHomology::SteppedHomology(const SurfaceMesh& m, int root_vertex, int root_face)
    : impl_(std::make_unique<Impl>(Impl{m, root_vertex, root_face, 0, {}, {}, {}})) {}

SteppedHomology::~SteppedHomology() = default;

bool SteppedHomology::done() const { return impl_->piece == 4; }

std::string SteppedHomology::next_piece() const {
  static const char* const names[] = {"checks", "the face tree", "the vertex tree", "the loops", ""};
  return names[impl_->piece];
}

bool SteppedHomology::step() {
  Impl& I = *impl_;
  const SurfaceMesh& m = I.m;
  switch (I.piece) {
    case 0:
      if (m.num_faces() == 0) throw MeshError("mesh has no faces: homology generators need a closed surface");
      for (int h = 0; h < m.num_halfedges(); ++h)
        if (m.twin(h) < 0)
          throw MeshError("mesh has a boundary: homology generators need a closed surface; add --fill-holes");
      if (count_components(m) != 1)
        throw MeshError("mesh is not connected: homology generators need one surface; add --largest-component");
      if (I.root_vertex < 0) I.root_vertex = m.tail(0);
      if (I.root_vertex >= m.num_vertices() || I.root_face < 0 || I.root_face >= m.num_faces())
        throw Error("homology root out of range");
      break;
    case 1: I.C = dual_cotree(m, I.root_face); break;
    case 2: I.T = primal_tree(m, I.C, I.root_vertex); break;
    case 3: {
      I.basis = generators_of(m, I.C, I.T);
      // Euler's formula over the used vertices: exactly 2 - chi edges are left.
      const int used = static_cast<int>(std::count_if(I.T.depth.begin(), I.T.depth.end(), [](int d) { return d >= 0; }));
      const int chi = used - m.num_edges() + m.num_faces();
      if (static_cast<int>(I.basis.dual_loops.size()) != 2 - chi)
        throw InternalError("tree-cotree left " + std::to_string(I.basis.dual_loops.size()) +
                            " edges on a surface of Euler characteristic " + std::to_string(chi));
      I.C = FaceTree();
      I.T = VertexTree();
      break;
    }
    default: return true;
  }
  ++I.piece;
  return done();
}

HomologyBasis SteppedHomology::take() {
  if (!done()) throw InternalError("SteppedHomology::take before the last piece");
  return std::move(impl_->basis);
}

HomologyBasis homology_generators(const SurfaceMesh& m, int root_vertex, int root_face) {
  SteppedHomology stepped(m, root_vertex, root_face);
  while (!stepped.step()) {
  }
  return stepped.take();
}

bool is_closed_dual_loop(const SurfaceMesh& m, const DualLoop& loop) {
  const auto& hs = loop.halfedges;
  if (hs.empty()) return false;
  for (size_t i = 0; i < hs.size(); ++i) {
    const int h = hs[i], next = hs[(i + 1) % hs.size()];
    if (h < 0 || h >= m.num_halfedges() || next < 0 || next >= m.num_halfedges() || m.twin(h) < 0) return false;
    if (SurfaceMesh::face_of(m.twin(h)) != SurfaceMesh::face_of(next)) return false;
  }
  return true;
}

bool is_closed_primal_loop(const SurfaceMesh& m, const std::vector<int>& hs) {
  if (hs.empty()) return false;
  for (size_t i = 0; i < hs.size(); ++i) {
    const int h = hs[i], next = hs[(i + 1) % hs.size()];
    if (h < 0 || h >= m.num_halfedges() || next < 0 || next >= m.num_halfedges()) return false;
    if (m.head(h) != m.tail(next)) return false;
  }
  return true;
}

int intersection_mod2(const SurfaceMesh& m, const DualLoop& dual, const std::vector<int>& primal) {
  std::vector<int> crossings(m.num_edges(), 0);
  for (int h : dual.halfedges) crossings[m.edge(h)] ^= 1;
  int parity = 0;
  for (int h : primal) parity ^= crossings[m.edge(h)];
  return parity;
}

}  // namespace bcs
