#include "core/mesh/repair/validate.h"

#include <algorithm>
#include <cmath>
#include <iterator>

#include "core/common/error.h"
#include "core/mesh/soup_edges.h"

namespace bcs {

namespace {

bool finite(const Vec3& p) { return std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z()); }

double finite_bbox_diagonal(const std::vector<Vec3>& p) {
  Vec3 lo = Vec3::Constant(INFINITY), hi = Vec3::Constant(-INFINITY);
  for (const auto& x : p)
    if (finite(x)) {
      lo = lo.cwiseMin(x);
      hi = hi.cwiseMax(x);
    }
  return lo.x() <= hi.x() ? (hi - lo).norm() : 0.0;
}

// The fans at each vertex: corners at a vertex are joined when their faces share an edge
// through that vertex (whatever the number of faces on the edge). A vertex has as many fans
// as corners less the joins that merged two fans, so only a pinch vertex's fans are named.
struct Fans {
  UnionFind corners;     // corner 3f+i sits at vertex triangle(f)[i]
  std::vector<int> count;  // per vertex
};
Fans vertex_fans(const TriangleSoup& s, const SoupEdges& se, const std::vector<bool>& proper) {
  const int nf = static_cast<int>(s.triangles.size());
  Fans fans{UnionFind(3 * nf), std::vector<int>(s.positions.size(), 0)};
  for (int f = 0; f < nf; ++f)
    if (proper[f])
      for (int v : s.triangles[f]) ++fans.count[v];
  auto corner_at = [&](int h, int v) {
    const int f = h / 3;
    for (int c = 0; c < 3; ++c)
      if (s.triangles[f][c] == v) return 3 * f + c;
    return -1;
  };
  for (int e = 0; e < se.num_edges(); ++e)
    for (int end = 0; end < 2; ++end) {
      const int v = se.vertices[e][end];
      const int c0 = corner_at(*se.begin(e), v);
      for (const int* h = se.begin(e) + 1; h != se.end(e); ++h)
        if (fans.corners.unite(c0, corner_at(*h, v))) --fans.count[v];
    }
  return fans;
}

}  // namespace

std::vector<bool> degenerate_face_mask(const TriangleSoup& s) {
  const int nv = static_cast<int>(s.positions.size());
  const double diag = finite_bbox_diagonal(s.positions);
  std::vector<bool> mask(s.triangles.size(), false);
  for (size_t f = 0; f < s.triangles.size(); ++f) {
    const auto& t = s.triangles[f];
    bool in_range = true;
    for (int c = 0; c < 3; ++c) in_range = in_range && t[c] >= 0 && t[c] < nv;
    if (!in_range) continue;  // invalid, not degenerate
    if (!is_proper_face(t, nv)) {
      mask[f] = true;
      continue;
    }
    const Vec3 &a = s.positions[t[0]], &b = s.positions[t[1]], &c = s.positions[t[2]];
    if (!finite(a) || !finite(b) || !finite(c)) continue;
    const double l2 = std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
    const double area = 0.5 * (b - a).cross(c - a).norm();
    mask[f] = area <= kDegenerateRelativeArea * l2 || std::sqrt(l2) <= kDegenerateRelativeArea * diag;
  }
  return mask;
}

namespace {

// The soup being validated, what the checks share, and the report they fill. The soup's
// edges are the first check (build_edges), so that no step does two checks' work.
struct SoupCheck {
  const TriangleSoup& s;
  ValidationReport& r;
  int nv, nf;
  SoupEdges se;
  std::vector<bool> proper;  // per face: three in-range, distinct vertex ids
  int proper_faces = 0;
  std::vector<int> comp_id;  // per proper face: its component (index into r.component_reports)

  SoupCheck(const TriangleSoup& soup, ValidationReport& report)
      : s(soup), r(report), nv(static_cast<int>(soup.positions.size())), nf(static_cast<int>(soup.triangles.size())) {}
  void build_edges() { se = build_soup_edges(s); }
  int component_of_edge(int e) const { return comp_id[*se.begin(e) / 3]; }

  void count_vertices_and_faces();
  void count_duplicate_faces();
  void label_components();
  void count_component_vertices();
  void check_edges();
  void measure_boundary_loops(UnionFind& boundary_graph);
  void check_pinch_vertices();
  void check_orientation();
  void measure_euler_and_genus();
};

// Sizes, non-finite vertices, proper / invalid / degenerate faces, unused vertices.
void SoupCheck::count_vertices_and_faces() {
  r.V = nv;
  r.F = nf;
  r.E = se.num_edges();
  for (const auto& p : s.positions) r.nonfinite_vertices += finite(p) ? 0 : 1;
  proper.assign(nf, false);
  std::vector<bool> used(nv, false);
  for (int f = 0; f < nf; ++f) {
    const auto& t = s.triangles[f];
    proper[f] = is_proper_face(t, nv);
    bool in_range = true;
    for (int c = 0; c < 3; ++c) {
      if (t[c] >= 0 && t[c] < nv) used[t[c]] = true;
      else in_range = false;
    }
    if (!in_range) ++r.invalid_faces;
    proper_faces += proper[f] ? 1 : 0;
  }
  for (int v = 0; v < nv; ++v) r.unused_vertices += used[v] ? 0 : 1;
  for (bool d : degenerate_face_mask(s)) r.degenerate_faces += d ? 1 : 0;
}

// Duplicates share every edge, so compare only the faces on each face's first edge.
void SoupCheck::count_duplicate_faces() {
  for (int f = 0; f < nf; ++f) {
    if (!proper[f]) continue;
    auto key = s.triangles[f];
    std::sort(key.begin(), key.end());
    const int e = se.edge_of[3 * f];
    for (const int* h = se.begin(e); h != se.end(e) && *h / 3 < f; ++h) {
      auto other = s.triangles[*h / 3];
      std::sort(other.begin(), other.end());
      if (other == key) {
        ++r.duplicate_faces;
        break;
      }
    }
  }
}

// Components: faces joined through shared edges, with their face counts.
void SoupCheck::label_components() {
  UnionFind comp(nf);
  for (int e = 0; e < se.num_edges(); ++e)
    for (const int* h = se.begin(e) + 1; h != se.end(e); ++h) comp.unite(*se.begin(e) / 3, *h / 3);
  comp_id.assign(nf, -1);
  std::vector<int> root_to_comp(nf, -1);
  for (int f = 0; f < nf; ++f) {
    if (!proper[f]) continue;
    const int root = comp.find(f);
    if (root_to_comp[root] < 0) {
      root_to_comp[root] = static_cast<int>(r.component_reports.size());
      r.component_reports.emplace_back();
    }
    comp_id[f] = root_to_comp[root];
    ++r.component_reports[comp_id[f]].faces;
  }
}

// Vertices per component. A vertex normally touches one; the rare vertex shared by several
// (a pinch between components) is counted once in each.
void SoupCheck::count_component_vertices() {
  auto& cr = r.component_reports;
  std::vector<int> vertex_comp(nv, -1);  // -2: several components
  for (int f = 0; f < nf; ++f)
    if (proper[f])
      for (int v : s.triangles[f]) vertex_comp[v] = vertex_comp[v] == -1 || vertex_comp[v] == comp_id[f] ? comp_id[f] : -2;
  std::vector<std::pair<int, int>> shared;  // (component, vertex) for the rare ones
  for (int f = 0; f < nf; ++f)
    if (proper[f])
      for (int v : s.triangles[f])
        if (vertex_comp[v] == -2) shared.emplace_back(comp_id[f], v);
  std::sort(shared.begin(), shared.end());
  shared.erase(std::unique(shared.begin(), shared.end()), shared.end());
  for (int v = 0; v < nv; ++v)
    if (vertex_comp[v] >= 0) ++cr[vertex_comp[v]].vertices;
  for (const auto& [c, v] : shared) ++cr[c].vertices;
}

// Edges per component, non-manifold edges (more than two faces), boundary edges and loops.
void SoupCheck::check_edges() {
  auto& cr = r.component_reports;
  UnionFind boundary_graph(nv);
  for (int e = 0; e < se.num_edges(); ++e) {
    ++cr[component_of_edge(e)].edges;
    const int k = se.num_faces_on(e);
    if (k > 2) {
      ++r.nonmanifold_edges;
      cr[component_of_edge(e)].manifold = false;
    } else if (k == 1) {
      ++r.boundary_edges;
      boundary_graph.unite(se.vertices[e][0], se.vertices[e][1]);
    }
  }
  measure_boundary_loops(boundary_graph);
}

// Loop lengths: boundary edges per connected piece of the boundary graph, longest first.
void SoupCheck::measure_boundary_loops(UnionFind& boundary_graph) {
  std::vector<int> loop_of_root(nv, -1);
  for (int e = 0; e < se.num_edges(); ++e) {
    if (se.num_faces_on(e) != 1) continue;
    const int root = boundary_graph.find(se.vertices[e][0]);
    if (loop_of_root[root] < 0) {
      loop_of_root[root] = static_cast<int>(r.boundary_loop_lengths.size());
      r.boundary_loop_lengths.push_back(0);
      ++r.component_reports[component_of_edge(e)].boundary_loops;
    }
    ++r.boundary_loop_lengths[loop_of_root[root]];
  }
  std::sort(r.boundary_loop_lengths.rbegin(), r.boundary_loop_lengths.rend());
}

// Pinch vertices. A component is non-manifold only where one vertex has several fans inside
// it (two spheres touching at a point are two manifold components and one pinch).
void SoupCheck::check_pinch_vertices() {
  Fans fans = vertex_fans(s, se, proper);
  for (int v = 0; v < nv; ++v) r.nonmanifold_vertices += fans.count[v] > 1 ? 1 : 0;
  if (r.nonmanifold_vertices == 0) return;
  std::vector<std::pair<int, int>> vertex_comp;  // (vertex, component) per fan of a pinch vertex
  for (int c = 0; c < 3 * nf; ++c) {
    const int v = s.triangles[c / 3][c % 3];
    if (proper[c / 3] && fans.count[v] > 1 && fans.corners.find(c) == c) vertex_comp.emplace_back(v, comp_id[c / 3]);
  }
  std::sort(vertex_comp.begin(), vertex_comp.end());
  for (size_t i = 1; i < vertex_comp.size(); ++i)
    if (vertex_comp[i] == vertex_comp[i - 1]) r.component_reports[vertex_comp[i].second].manifold = false;
}

// Orientation: propagate a sign per face over two-face edges (BFS); a conflict means a
// non-orientable component, a flipped neighbour an inconsistent one.
void SoupCheck::check_orientation() {
  auto& cr = r.component_reports;
  // Adjacency through two-face edges (CSR): (neighbour, same direction along the edge).
  std::vector<int> adj_first(nf + 1, 0);
  std::vector<std::pair<int, bool>> adj_list;
  std::vector<std::array<int, 3>> links;  // (f, g, same)
  links.reserve(2 * static_cast<std::size_t>(se.num_edges()));
  for (int e = 0; e < se.num_edges(); ++e) {
    if (se.num_faces_on(e) != 2) continue;
    const int h0 = se.begin(e)[0], h1 = se.begin(e)[1];
    const bool same = soup_tail(s, h0) == soup_tail(s, h1);
    if (same) {
      r.consistently_oriented = false;
      cr[component_of_edge(e)].consistently_oriented = false;
    }
    links.push_back({h0 / 3, h1 / 3, same});
    links.push_back({h1 / 3, h0 / 3, same});
  }
  for (const auto& l : links) ++adj_first[l[0] + 1];
  for (int f = 0; f < nf; ++f) adj_first[f + 1] += adj_first[f];
  adj_list.resize(links.size());
  std::vector<int> fill(adj_first.begin(), adj_first.end() - 1);
  for (const auto& l : links) adj_list[fill[l[0]]++] = {l[1], l[2] != 0};

  std::vector<int> sign(nf, 0);
  std::vector<int> queue;  // every face enters once: a plain array read from `next`
  queue.reserve(nf);
  std::size_t next = 0;
  for (int f0 = 0; f0 < nf; ++f0) {
    if (!proper[f0] || sign[f0] != 0) continue;
    sign[f0] = 1;
    queue.push_back(f0);
    while (next < queue.size()) {
      const int f = queue[next++];
      for (int i = adj_first[f]; i < adj_first[f + 1]; ++i) {
        const auto [g, same] = adj_list[i];
        const int want = same ? -sign[f] : sign[f];
        if (sign[g] == 0) {
          sign[g] = want;
          queue.push_back(g);
        } else if (sign[g] != want) {
          r.orientable = false;
          cr[comp_id[f]].orientable = false;
        }
      }
    }
  }
}

// Euler characteristic and genus, whole and per component (largest component first).
void SoupCheck::measure_euler_and_genus() {
  auto& cr = r.component_reports;
  r.chi = (nv - r.unused_vertices) - r.E + proper_faces;
  for (auto& c : cr) {
    c.chi = c.vertices - c.edges + c.faces;
    if (c.manifold && c.orientable && (2 - c.chi - c.boundary_loops) % 2 == 0) c.genus = (2 - c.chi - c.boundary_loops) / 2;
  }
  std::stable_sort(cr.begin(), cr.end(), [](const auto& a, const auto& b) { return a.faces > b.faces; });
  r.components = static_cast<int>(cr.size());
  if (r.components == 1 && r.closed() && r.manifold() && r.orientable && r.invalid_faces == 0 && r.nonfinite_vertices == 0 &&
      cr[0].genus)
    r.genus = cr[0].genus;
}

}  // namespace

namespace {

// The checks in the order they run (each needs the ones before it), with their names.
struct CheckStep {
  void (SoupCheck::*run)();
  const char* name;
};
constexpr CheckStep kChecks[] = {
    {&SoupCheck::build_edges, "edges"},
    {&SoupCheck::count_vertices_and_faces, "vertices and faces"},
    {&SoupCheck::count_duplicate_faces, "duplicate faces"},
    {&SoupCheck::label_components, "components"},
    {&SoupCheck::count_component_vertices, "vertices per component"},
    {&SoupCheck::check_edges, "boundary and non-manifold edges"},
    {&SoupCheck::check_pinch_vertices, "pinch vertices"},
    {&SoupCheck::check_orientation, "orientation"},
    {&SoupCheck::measure_euler_and_genus, "Euler characteristic and genus"},
};
constexpr int kCheckCount = static_cast<int>(std::size(kChecks));

}  // namespace

struct SteppedValidation::Checks {
  ValidationReport report;
  SoupCheck check;
  explicit Checks(const TriangleSoup& s) : check(s, report) { report.name = s.name; }
};

SteppedValidation::SteppedValidation(const TriangleSoup& soup) : checks_(std::make_unique<Checks>(soup)) {}
SteppedValidation::~SteppedValidation() = default;

bool SteppedValidation::step() {
  if (next_ < kCheckCount) (checks_->check.*kChecks[next_++].run)();
  return done();
}

bool SteppedValidation::done() const { return next_ == kCheckCount; }

std::string SteppedValidation::next_check() const { return done() ? "" : kChecks[next_].name; }

double SteppedValidation::progress() const { return static_cast<double>(next_) / kCheckCount; }

const ValidationReport& SteppedValidation::report() const {
  if (!done()) throw InternalError("the validation report was read before its last check ran");
  return checks_->report;
}

ValidationReport validate(const TriangleSoup& s) {
  SteppedValidation v(s);
  while (!v.step()) {
  }
  return v.report();
}

}  // namespace bcs
