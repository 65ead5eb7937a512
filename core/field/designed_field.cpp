#include "core/field/designed_field.h"

#include <cmath>
#include <algorithm>
#include <array>
#include <cstdio>
#include <numbers>
#include <queue>
#include <string>
#include <unordered_map>

#include "core/common/error.h"
#include "core/field/capped_rotation.h"
#include "core/field/holonomy.h"
#include "core/field/transport.h"
#include "core/mesh/split_edges.h"

namespace bcs {

namespace {

constexpr double kRotationCap = 0.9;  // x pi/N: the capped field keeps a margin below the bound
constexpr int kMaxRefineRounds = 40;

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

// Which edges to split where the capped field still turns by more than `cap` (docs/math.md): an
// edge over the cap lies on a saturated cut (vertices whose constraints need more rotation than
// the edges leaving them can carry below the cap), and its excess says how many edges the cut
// lacks. In each face of such an edge, the face's edge with the least rotation has both ends on
// one side of the cut, so splitting it adds an edge from the opposite corner across the cut,
// beside the over-rotated one: next to a sharp or singular vertex this raises its valence
// (1-to-4 subdivision never does), further out it grades the mesh. Splits are dealt out in
// proportion to the excess (largest first, a fraction carried on), the longer candidate
// first so that triangles stay fat.
std::vector<int> edges_to_split(const SurfaceMesh& mesh, const std::vector<double>& rotation, double cap) {
  constexpr double kSplitsPerExcess = 0.7;  // per cap of excess: one split serves the cuts on both of its sides
  std::vector<int> over;
  for (int e = 0; e < mesh.num_edges(); ++e)
    if (std::abs(rotation[e]) > cap) over.push_back(e);
  std::sort(over.begin(), over.end(), [&](int a, int b) { return std::abs(rotation[a]) > std::abs(rotation[b]); });
  auto length2 = [&](int e) {
    const int h = mesh.edge_halfedge(e);
    return (mesh.position(mesh.tail(h)) - mesh.position(mesh.head(h))).squaredNorm();
  };
  std::vector<char> chosen(mesh.num_edges(), 0);
  std::vector<int> out;
  double owed = 0.5;  // the worst edge gets a split whatever its excess
  for (int e : over) {
    owed += kSplitsPerExcess * (std::abs(rotation[e]) - cap) / cap;
    if (owed < 0.5) continue;
    std::array<int, 2> pick{};
    for (int side = 0; side < 2; ++side) {
      const int h = side ? mesh.twin(mesh.edge_halfedge(e)) : mesh.edge_halfedge(e);
      const int a = mesh.edge(SurfaceMesh::next(h)), b = mesh.edge(SurfaceMesh::prev(h));
      pick[side] = std::abs(rotation[a]) <= std::abs(rotation[b]) ? a : b;
    }
    if (length2(pick[1]) > length2(pick[0])) std::swap(pick[0], pick[1]);
    for (int j = 0; j < 2 && owed >= 0.5; ++j, owed -= 1)
      if (!chosen[pick[j]]) {
        chosen[pick[j]] = 1;
        out.push_back(pick[j]);
      }
    owed = std::min(owed, 0.5);  // what this edge could not take waits for the next round
  }
  return out;
}

// Per-edge signs of `coarse` carried to `fine` = split_edges(coarse, split): an edge keeps its
// sign on both halves (oriented by each edge's canonical direction), new edges get 0.
std::vector<signed char> carry_edge_signs(const SurfaceMesh& coarse, const SurfaceMesh& fine, const std::vector<int>& split,
                                          const std::vector<signed char>& sign) {
  const int nv = coarse.num_vertices();
  std::vector<int> split_at;  // appended vertex i lies on coarse edge split_at[i] (split_edges' order)
  std::vector<char> seen(coarse.num_edges(), 0);
  for (int e : split)
    if (!seen[e]) {
      seen[e] = 1;
      split_at.push_back(e);
    }
  auto coarse_edge = [&](int a, int b) {  // the coarse halfedge a -> b, or -1
    for (int h : coarse.outgoing_halfedges(a))
      if (coarse.head(h) == b) return h;
    return -1;
  };
  std::vector<signed char> out(fine.num_edges(), 0);
  for (int e = 0; e < fine.num_edges(); ++e) {
    const int h = fine.edge_halfedge(e), a = fine.tail(h), b = fine.head(h);
    int along = -1;  // the coarse halfedge this fine edge runs along, in its direction
    if (a < nv && b < nv) {
      along = coarse_edge(a, b);
    } else if ((a < nv) != (b < nv)) {
      const int m = a < nv ? b : a, old = a < nv ? a : b;
      const int ch = coarse.edge_halfedge(split_at[m - nv]);
      if (coarse.tail(ch) == old || coarse.head(ch) == old)
        along = (coarse.tail(ch) == a || coarse.head(ch) == b) ? ch : coarse.twin(ch);
    }
    if (along < 0) continue;
    const int ce = coarse.edge(along);
    out[e] = static_cast<signed char>(coarse.edge_halfedge(ce) == along ? sign[ce] : -sign[ce]);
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

  std::vector<signed char> capped;  // the edges the last capped field held at the cap (on out.mesh)
  for (int round = 0;; ++round) {
    PrescribedField pf = current->solve(N, sing, hol);
    if (round == 0) {  // keep the designed holonomies fixed through refinement
      hol.assign(pf.holonomy.begin(), pf.holonomy.end());
    }
    // The designed rotations themselves must stay below pi/N: a larger one wraps to another
    // principal value, and the field would read back other singularities. When the smoothest
    // field turns too much, the smoothest one under a cap may not.
    if (pf.max_rotation_over_bound * bound >= bound - kRepresentabilityMargin) {
      CappedRotationField c = capped_rotation_field(out.mesh, out.generators, N, sing, hol, std::move(pf),
                                                    kRotationCap * bound, capped);
      pf = std::move(c.field);
      capped = std::move(c.capped);
    }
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
      out.geometry = current->geometry();
      out.refine_rounds = round;
      out.faces_added = out.mesh.num_faces() - f0;
      out.vertices_added = out.mesh.num_vertices() - mesh.num_vertices();
      return out;
    }
    const double over = pf.max_rotation_over_bound;
    if (!options.allow_refine)
      throw FieldError("the field turns by " + fmt(over) + " x pi/N across an edge (principal matching needs < 1): drop --no-refine to refine the mesh, lower N, or spread the singularities apart");
    const std::vector<int> split = edges_to_split(out.mesh, pf.rotation, kRotationCap * bound);
    if (split.empty() || out.mesh.num_faces() + 2 * static_cast<int>(split.size()) > cap || round >= kMaxRefineRounds)
      throw FieldError("the field still turns by " + fmt(over) + " x pi/N across an edge after refining to " +
                       std::to_string(out.mesh.num_faces()) + " faces (cap " + std::to_string(cap) +
                       "): lower N, spread the singularities apart, or start from a finer mesh");
    EdgeSplitResult r = split_edges(out.mesh, split);
    SurfaceMesh fine = SurfaceMesh::from_soup(r.soup);
    capped = carry_edge_signs(out.mesh, fine, split, capped);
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
