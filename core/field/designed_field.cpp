#include "core/field/designed_field.h"

#include <cmath>
#include <algorithm>
#include <cstdio>
#include <numbers>
#include <queue>
#include <string>
#include <unordered_map>

#include "core/common/error.h"
#include "core/field/holonomy.h"
#include "core/field/transport.h"
#include "core/mesh/split_edges.h"

namespace bcs {

namespace {

// Fine halfedges crossing from one coarse face into another, keyed by the coarse pair.
std::unordered_map<long long, int> coarse_crossings(const SurfaceMesh& fine, const std::vector<int>& parent) {
  std::unordered_map<long long, int> map;
  for (int h = 0; h < fine.num_halfedges(); ++h) {
    const int t = fine.twin(h);
    if (t < 0) continue;
    const long long a = parent[SurfaceMesh::face_of(h)], b = parent[SurfaceMesh::face_of(t)];
    if (a != b) map.emplace(a * (1LL << 32) + b, h);
  }
  return map;
}

// Dual path between two fine faces that both lie in the same coarse face.
void append_path_inside(const SurfaceMesh& fine, const std::vector<int>& parent, int from, int to,
                        std::vector<int>& out) {
  if (from == to) return;
  std::unordered_map<int, int> came;  // face -> entering halfedge
  std::queue<int> q;
  q.push(from);
  came[from] = -1;
  while (!q.empty() && !came.count(to)) {
    const int f = q.front();
    q.pop();
    for (int c = 0; c < 3; ++c) {
      const int h = SurfaceMesh::halfedge(f, c), t = fine.twin(h);
      if (t < 0) continue;
      const int g = SurfaceMesh::face_of(t);
      if (parent[g] != parent[from] || came.count(g)) continue;
      came[g] = h;
      q.push(g);
    }
  }
  if (!came.count(to)) throw InternalError("refined faces of one coarse face are not connected");
  std::vector<int> rev;
  for (int f = to; came[f] >= 0; f = SurfaceMesh::face_of(came[f])) rev.push_back(came[f]);
  out.insert(out.end(), rev.rbegin(), rev.rend());
}

DualLoop carry(const SurfaceMesh& coarse, const SurfaceMesh& fine, const std::vector<int>& parent,
               const std::unordered_map<long long, int>& map, const DualLoop& loop) {
  std::vector<int> crossing;
  for (int h : loop.halfedges) {
    const long long a = SurfaceMesh::face_of(h), b = SurfaceMesh::face_of(coarse.twin(h));
    auto it = map.find(a * (1LL << 32) + b);
    if (it == map.end()) throw InternalError("a generator crossing has no counterpart on the refined mesh");
    crossing.push_back(it->second);
  }
  DualLoop out;
  const size_t m = crossing.size();
  for (size_t i = 0; i < m; ++i) {
    out.halfedges.push_back(crossing[i]);
    const int entered = SurfaceMesh::face_of(fine.twin(crossing[i]));
    append_path_inside(fine, parent, entered, SurfaceMesh::face_of(crossing[(i + 1) % m]), out.halfedges);
  }
  return out;
}

// Which edges to split where the designed field turns too much (docs/math.md, "Valence bound"):
// - a vertex whose own constraint needs more than half the bound per incident edge
//   (|2 pi k/N - K| / valence: high order, sharp, low valence) cannot be fixed by subdividing
//   (1-to-4 keeps old valences); split the edges opposite it, which raises its valence, and
//   leave the edges at it alone. Adjacent such vertices take turns (an independent set).
// - elsewhere the rotation is a smooth gradient, which halves with the edge length: split all
//   edges of the two faces of an over-rotated edge.
std::vector<int> edges_to_split(const SurfaceMesh& mesh, const std::vector<double>& rotation,
                                const std::vector<double>& defects, const std::vector<int>& k, int N) {
  const double bound = std::numbers::pi / N, limit = 0.8 * bound;
  const int nv = mesh.num_vertices();
  std::vector<double> need(nv, 0.0);
  for (int v = 0; v < nv; ++v) {
    const auto ring = mesh.outgoing_halfedges(v);
    need[v] = std::abs(2 * std::numbers::pi * k[v] / N - defects[v]) / std::max<size_t>(1, ring.size());
  }
  std::vector<int> order;
  for (int v = 0; v < nv; ++v)
    if (need[v] > 0.5 * bound) order.push_back(v);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return need[a] > need[b]; });
  std::vector<char> limited(nv, 0), blocked(nv, 0);
  for (int v : order) {
    if (blocked[v]) continue;
    limited[v] = 1;
    for (int h : mesh.outgoing_halfedges(v)) blocked[mesh.head(h)] = 1;
  }
  std::vector<char> split(mesh.num_edges(), 0);
  for (int e = 0; e < mesh.num_edges(); ++e) {
    if (std::abs(rotation[e]) <= limit) continue;
    const int h = mesh.edge_halfedge(e);
    if (need[mesh.tail(h)] > 0.5 * bound || need[mesh.head(h)] > 0.5 * bound) continue;
    for (int side : {h, mesh.twin(h)})
      for (int c = 0; c < 3; ++c) split[mesh.edge(SurfaceMesh::halfedge(SurfaceMesh::face_of(side), c))] = 1;
  }
  for (int v = 0; v < nv; ++v)
    if (limited[v])
      for (int h : mesh.outgoing_halfedges(v)) split[mesh.edge(SurfaceMesh::next(h))] = 1;
  std::vector<int> out;
  for (int e = 0; e < mesh.num_edges(); ++e) {
    const int h = mesh.edge_halfedge(e);
    if (split[e] && !limited[mesh.tail(h)] && !limited[mesh.head(h)]) out.push_back(e);
  }
  return out;
}

std::string fmt(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f", x);
  return b;
}

}  // namespace

DualLoop carry_dual_loop(const SurfaceMesh& coarse, const SurfaceMesh& fine, const std::vector<int>& parent_face,
                         const DualLoop& loop) {
  return carry(coarse, fine, parent_face, coarse_crossings(fine, parent_face), loop);
}

DesignedField design_field(const SurfaceMesh& mesh, const std::vector<DualLoop>& generators,
                           const PrescribedFieldSolver& solver, int N, const std::vector<Singularity>& sing,
                           const std::vector<std::optional<int>>& holonomy, const FieldDesignOptions& options) {
  const int f0 = mesh.num_faces();
  const int cap = options.max_faces > 0 ? options.max_faces : std::max(8 * f0, f0 + 200000);
  const double bound = std::numbers::pi / N;

  DesignedField out;
  out.mesh = mesh;
  out.generators = generators;
  out.parent_face.resize(f0);
  for (int f = 0; f < f0; ++f) out.parent_face[f] = f;
  std::unique_ptr<PrescribedFieldSolver> own;  // solver for a refined mesh
  const PrescribedFieldSolver* current = &solver;
  std::vector<std::optional<int>> hol = holonomy;

  for (int round = 0;; ++round) {
    PrescribedField pf = current->solve(N, sing, hol);
    if (round == 0) {  // keep the designed holonomies fixed through refinement
      hol.assign(pf.holonomy.begin(), pf.holonomy.end());
    }
    // The designed rotations themselves must stay below pi/N: a larger one wraps to another
    // principal value, and the field would read back other singularities.
    if (pf.max_rotation_over_bound * bound < bound - kRepresentabilityMargin) {
      FieldAnalysis a = analyze_field(out.mesh, current->transport(), current->angle_defects(), pf.field, out.generators);
      if (!a.representable) throw InternalError("designed rotations below pi/N read back above it");
      out.field = std::move(pf.field);
      std::vector<int> want(out.mesh.num_vertices(), 0);
      for (const auto& s : sing) want[s.vertex] = s.k;
      if (want != a.k) throw InternalError("a representable designed field reads back other singularities");
      for (size_t i = 0; i < a.holonomy.size(); ++i)
        if (a.holonomy[i] != *hol[i]) throw InternalError("a representable designed field reads back other holonomies");
      out.analysis = std::move(a);
      out.refine_rounds = round;
      out.faces_added = out.mesh.num_faces() - f0;
      out.vertices_added = out.mesh.num_vertices() - mesh.num_vertices();
      return out;
    }
    const double over = pf.max_rotation_over_bound;
    if (!options.allow_refine)
      throw FieldError("the field turns by " + fmt(over) + " x pi/N across an edge (principal matching needs < 1): drop --no-refine to refine the mesh, lower N, or spread the singularities apart");
    std::vector<int> kv(out.mesh.num_vertices(), 0);
    for (const auto& s : sing) kv[s.vertex] = s.k;
    const std::vector<int> split = edges_to_split(out.mesh, pf.rotation, current->angle_defects(), kv, N);
    if (split.empty() || out.mesh.num_faces() + 2 * static_cast<int>(split.size()) > cap || round >= 16)
      throw FieldError("the field still turns by " + fmt(over) + " x pi/N across an edge after refining to " +
                       std::to_string(out.mesh.num_faces()) + " faces (cap " + std::to_string(cap) +
                       "): lower N, spread the singularities apart, or start from a finer mesh");
    EdgeSplitResult r = split_edges(out.mesh, split);
    SurfaceMesh fine = SurfaceMesh::from_soup(r.soup);
    const auto map = coarse_crossings(fine, r.parent_face);
    std::vector<DualLoop> loops;
    for (const auto& g : out.generators) loops.push_back(carry(out.mesh, fine, r.parent_face, map, g));
    std::vector<int> parent(fine.num_faces());
    for (int f = 0; f < fine.num_faces(); ++f) parent[f] = out.parent_face[r.parent_face[f]];
    out.mesh = std::move(fine);
    out.generators = std::move(loops);
    out.parent_face = std::move(parent);
    own = std::make_unique<PrescribedFieldSolver>(out.mesh, out.generators);
    current = own.get();
  }
}

}  // namespace bcs
