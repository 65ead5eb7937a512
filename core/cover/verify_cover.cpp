#include "core/cover/verify_cover.h"

#include <numbers>
#include <numeric>
#include <string>

#include "core/common/error.h"
#include "core/cover/lifted_field.h"
#include "core/field/face_frames.h"
#include "core/field/matching.h"
#include "core/field/singularities.h"
#include "core/field/transport.h"
#include "core/mesh/geometry.h"
#include "core/mesh/topology.h"

namespace bcs {

namespace {

using std::to_string;

// At most this many failures are listed, whatever their kind, then one line says how many
// more there were: a badly broken cover still gives a readable report.
constexpr int kMaxListedFailures = 20;

struct Failures {
  std::vector<std::string>& out;
  int count = 0;
  void add(const std::string& s) {
    if (count++ < kMaxListedFailures) out.push_back(s);
  }
};

}  // namespace

// The checks of the header, one function each, in its order. The structure half runs them
// until one fails that the next ones need (a cover that is not closed has no vertex fans to
// count); each fills its part of the report and adds its failures.
struct CoverCheck::Impl {
  const SurfaceMesh& base;
  const RosyField& field;
  const SurfaceMesh& cover;
  std::vector<int> own_base_face, own_direction;  // when made from a BranchedCover
  const std::vector<int>* base_face;
  const std::vector<int>* direction;
  const std::vector<int>* base_vertex;
  CoverReport r;
  Failures fail{r.failures};
  bool structure_ok = false;  // the lifted indices are measured only on a sound surface
  // From the structure half, for the lifted one.
  FaceFrames base_frames;
  std::vector<double> base_transport;
  EdgeMatching base_matching;
  std::vector<int> k, preimages, corners;

  Impl(const SurfaceMesh& b, const RosyField& f, const SurfaceMesh& c) : base(b), field(f), cover(c) {}

  bool check_sizes();
  void measure_base_indices();
  bool check_closed_and_orientable();
  bool check_covering_map();
  bool check_manifold();
  void measure_topology();
  void check_preimages();
  void check_riemann_hurwitz();

  std::vector<int> measure_lifted_indices();
  void colocated_lifted_geometry(RosyField& lifted, std::vector<double>& transport, std::vector<double>& defects) const;
  void check_lifted_indices(const std::vector<int>& lifted);
  void list_ramification(const std::vector<int>& lifted);
};

// Sizes: the field, the cover and the map agree in their counts, every id in range.
bool CoverCheck::Impl::check_sizes() {
  const int N = field.N;
  const long long expected_faces = static_cast<long long>(N) * base.num_faces();
  bool ok = true;
  auto bad = [&](const std::string& s) { fail.add(s); ok = false; };
  if (static_cast<int>(field.angle.size()) != base.num_faces())
    bad("the field has " + to_string(field.angle.size()) + " faces but the base has " + to_string(base.num_faces()));
  if (cover.num_faces() != expected_faces)
    bad("the cover has " + to_string(cover.num_faces()) + " faces but an " + to_string(N) + "-fold cover of " +
        to_string(base.num_faces()) + " faces needs " + to_string(expected_faces));
  if (static_cast<int>(base_face->size()) != cover.num_faces() || static_cast<int>(direction->size()) != cover.num_faces())
    bad("the map lists " + to_string(base_face->size()) + " faces but the cover has " + to_string(cover.num_faces()));
  if (static_cast<int>(base_vertex->size()) != cover.num_vertices())
    bad("the map lists " + to_string(base_vertex->size()) + " vertices but the cover has " +
        to_string(cover.num_vertices()));
  if (!ok) return false;
  for (size_t f = 0; f < base_face->size(); ++f)
    if ((*base_face)[f] < 0 || (*base_face)[f] >= base.num_faces() || (*direction)[f] < 0 || (*direction)[f] >= N) {
      bad("cover face " + to_string(f) + " maps to base face " + to_string((*base_face)[f]) + " with direction " +
          to_string((*direction)[f]) + ", out of range (" + to_string(base.num_faces()) + " faces, N = " +
          to_string(N) + ")");
      break;
    }
  for (size_t p = 0; p < base_vertex->size(); ++p)
    if ((*base_vertex)[p] < 0 || (*base_vertex)[p] >= base.num_vertices()) {
      bad("cover vertex " + to_string(p) + " maps to base vertex " + to_string((*base_vertex)[p]) + ", out of range");
      break;
    }
  return ok;
}

// The base's side: the matching the cover must follow and the indices the formulas use.
void CoverCheck::Impl::measure_base_indices() {
  base_frames = face_frames(base);
  base_transport = edge_transport(base, base_frames);
  base_matching = principal_matching(base, base_transport, field);
  k = vertex_index_k(base, base_matching, angle_defects(base));
}

// Closed and orientable: every halfedge glued to one that runs the other way.
bool CoverCheck::Impl::check_closed_and_orientable() {
  r.closed = true;
  r.orientable = true;
  for (int h = 0; h < cover.num_halfedges(); ++h) {
    const int t = cover.twin(h);
    if (t < 0) {
      if (r.closed) fail.add("cover halfedge " + to_string(h) + " is not glued: the cover is not closed");
      r.closed = false;
    } else if (cover.twin(t) != h || cover.tail(t) != cover.head(h) || cover.head(t) != cover.tail(h)) {
      if (r.orientable)
        fail.add("cover halfedges " + to_string(h) + " and " + to_string(t) +
                 " are glued but do not run opposite between the same vertices: not an oriented surface");
      r.orientable = false;
    }
  }
  return r.closed && r.orientable;
}

// Covering map, face for face: corner i over corner i, each glued edge over the base edge,
// directions matched across it, and the N faces over a base face carry each direction once.
bool CoverCheck::Impl::check_covering_map() {
  const int N = field.N;
  const std::vector<int>&bf = *base_face, &dir = *direction, &bv = *base_vertex;
  r.covering_map = true;
  std::vector<bool> carried(static_cast<size_t>(base.num_faces()) * N, false);
  for (int cf = 0; cf < cover.num_faces() && r.covering_map; ++cf) {
    const int f = bf[cf];
    const size_t slot = static_cast<size_t>(f) * N + dir[cf];
    if (carried[slot]) {
      fail.add("direction " + to_string(dir[cf]) + " of base face " + to_string(f) + " is carried by two cover faces (one is " +
               to_string(cf) + ")");
      r.covering_map = false;
    }
    carried[slot] = true;
    for (int i = 0; i < 3 && r.covering_map; ++i) {
      const int H = 3 * cf + i, h = 3 * f + i;
      if (bv[cover.tail(H)] != base.tail(h)) {
        fail.add("corner " + to_string(i) + " of cover face " + to_string(cf) + " lies over base vertex " +
                 to_string(bv[cover.tail(H)]) + " but corner " + to_string(i) + " of base face " + to_string(f) +
                 " is base vertex " + to_string(base.tail(h)));
        r.covering_map = false;
        break;
      }
      const int T = cover.twin(H), t = base.twin(h);
      const int g = bf[SurfaceMesh::face_of(T)];
      if (t < 0 || g != SurfaceMesh::face_of(t) || SurfaceMesh::corner_of(T) != SurfaceMesh::corner_of(t)) {
        fail.add("cover halfedge " + to_string(H) + " over base halfedge " + to_string(h) +
                 " is glued to a cover halfedge over base halfedge " + to_string(3 * g + SurfaceMesh::corner_of(T)) +
                 ", not over its base twin " + to_string(t));
        r.covering_map = false;
        break;
      }
      const int want = (dir[cf] + base_matching.crossing_gap(base, h)) % N;
      if (dir[SurfaceMesh::face_of(T)] != want) {
        fail.add("cover face " + to_string(cf) + " (direction " + to_string(dir[cf]) + " of base face " + to_string(f) +
                 ") is glued to direction " + to_string(dir[SurfaceMesh::face_of(T)]) + " of base face " + to_string(g) +
                 " but the field matches it to direction " + to_string(want));
        r.covering_map = false;
      }
    }
  }
  return r.covering_map;
}

// Manifold vertex links: the corners of each cover vertex form exactly one fan.
bool CoverCheck::Impl::check_manifold() {
  const int ncv = cover.num_vertices();
  r.manifold = true;
  corners.assign(ncv, 0);
  for (int h = 0; h < cover.num_halfedges(); ++h) ++corners[cover.tail(h)];
  for (int p = 0; p < ncv; ++p) {
    const int h0 = cover.vertex_halfedge(p);
    if (h0 < 0) {
      fail.add("cover vertex " + to_string(p) + " is used by no face");
      r.manifold = false;
      continue;
    }
    int turns = 0, h = h0;
    do {
      h = cover.rotate_ccw(h);
      ++turns;
    } while (h >= 0 && h != h0 && turns <= corners[p]);
    if (h != h0 || turns != corners[p]) {
      fail.add("cover vertex " + to_string(p) + " (over base vertex " + to_string((*base_vertex)[p]) + ") has " +
               to_string(corners[p]) + " corners but its fan closes after " + to_string(turns) +
               ": not a manifold vertex");
      r.manifold = false;
    }
  }
  return r.manifold;
}

// Topology: chi, components through glued edges, and the genus of each.
void CoverCheck::Impl::measure_topology() {
  r.chi_cover = cover.euler_characteristic();
  int nc = 0;
  const std::vector<int> comp = face_components(cover, &nc);
  std::vector<long long> chi(nc, 0);
  for (int f = 0; f < cover.num_faces(); ++f) ++chi[comp[f]];
  for (int e = 0; e < cover.num_edges(); ++e) --chi[comp[SurfaceMesh::face_of(cover.edge_halfedge(e))]];
  for (int p = 0; p < cover.num_vertices(); ++p) ++chi[comp[SurfaceMesh::face_of(cover.vertex_halfedge(p))]];
  r.components = nc;
  for (int c = 0; c < nc; ++c) {
    if (chi[c] > 2 || (2 - chi[c]) % 2 != 0)
      fail.add("cover component " + to_string(c) + " has Euler characteristic " + to_string(chi[c]) +
               ", impossible for a closed orientable surface");
    r.components_genus.push_back(static_cast<int>((2 - chi[c]) / 2));
    r.handles += r.components_genus.back();
  }
  if (nc == 1) r.genus = r.components_genus[0];
}

// Lifts: gcd(k_v, N) preimages per base vertex, e x valence corners per cover vertex.
void CoverCheck::Impl::check_preimages() {
  const int N = field.N;
  const std::vector<int>& bv = *base_vertex;
  preimages.assign(base.num_vertices(), 0);
  for (int p = 0; p < cover.num_vertices(); ++p) ++preimages[bv[p]];
  std::vector<int> valence(base.num_vertices(), 0);
  for (int h = 0; h < base.num_halfedges(); ++h) ++valence[base.tail(h)];
  for (int v = 0; v < base.num_vertices(); ++v) {
    const int d = std::gcd(k[v], N);
    if (preimages[v] != d)
      fail.add("base vertex " + to_string(v) + " (index " + index_string(k[v], N) + ") has " + to_string(preimages[v]) +
               " preimages but gcd(k, N) = " + to_string(d));
  }
  for (int p = 0; p < cover.num_vertices(); ++p) {
    const int v = bv[p];
    const int e = N / std::gcd(k[v], N);
    if (corners[p] != e * valence[v])
      fail.add("cover vertex " + to_string(p) + " over base vertex " + to_string(v) + " has " + to_string(corners[p]) +
               " corners but e x valence = " + to_string(e) + " x " + to_string(valence[v]));
  }
}

// Riemann-Hurwitz, both sides; the paper's handle formula where it applies.
void CoverCheck::Impl::check_riemann_hurwitz() {
  const int N = field.N;
  long long rhs = static_cast<long long>(N) * r.chi_base;
  int singular = 0;
  bool first_order = true;
  for (int v = 0; v < base.num_vertices(); ++v) {
    if (k[v] == 0) continue;
    rhs -= N - std::gcd(k[v], N);
    ++singular;
    first_order = first_order && (k[v] == 1 || k[v] == -1);
  }
  r.riemann_hurwitz_lhs = r.chi_cover;
  r.riemann_hurwitz_rhs = static_cast<int>(rhs);
  r.riemann_hurwitz_holds = r.chi_cover == rhs;
  if (!r.riemann_hurwitz_holds)
    fail.add("Riemann-Hurwitz fails: the cover has chi = " + to_string(r.chi_cover) + " but N chi(S) - sum(N - gcd) = " +
             to_string(rhs));
  if (r.components == 1 && count_components(base) == 1 && first_order) {
    const long long two_g = static_cast<long long>(N) * (2 - r.chi_base) + static_cast<long long>(singular - 2) * (N - 1);
    r.handles_formula = static_cast<int>(two_g / 2);
    if (two_g % 2 != 0 || *r.handles_formula != r.handles)
      fail.add("the cover has " + to_string(r.handles) + " handles but N g(S) + (S/2 - 1)(N - 1) = " + to_string(two_g) +
               "/2");
  }
}

// The construction puts every cover vertex at its base vertex, and the covering map (checked)
// puts corner i of each cover face over corner i of its base face: then each cover face is its
// base face exactly, and its frame, the transport across its edges and its corner angles are
// the base's, looked up instead of recomputed (the same functions of the same coordinates).
void CoverCheck::Impl::colocated_lifted_geometry(RosyField& lifted, std::vector<double>& transport,
                                                  std::vector<double>& defects) const {
  const std::vector<int>&bf = *base_face, &dir = *direction;
  for (int cf = 0; cf < cover.num_faces(); ++cf)
    lifted.angle[cf] = tangent_angle(base_frames, bf[cf], rosy_direction(base_frames, field, bf[cf], dir[cf]));
  const auto base_halfedge = [&](int H) { return 3 * bf[SurfaceMesh::face_of(H)] + SurfaceMesh::corner_of(H); };
  transport.resize(cover.num_edges());
  for (int e = 0; e < cover.num_edges(); ++e)
    transport[e] = crossing_transport(base, base_transport, base_halfedge(cover.edge_halfedge(e)));
  std::vector<double> base_corner(base.num_halfedges());
  for (int h = 0; h < base.num_halfedges(); ++h) base_corner[h] = corner_angle(base, h);
  defects.assign(cover.num_vertices(), 2 * std::numbers::pi);
  for (int H = 0; H < cover.num_halfedges(); ++H) defects[cover.tail(H)] -= base_corner[base_halfedge(H)];
}

// Lifted index: the N = 1 field the cover carries, measured on the cover itself with
// principal matching (vertex_index_k checks Poincare-Hopf on the cover). A cover whose
// vertices were moved (a realization) is measured from its own geometry, with the field
// pushed forward onto each moved face (lifted_field.h). Empty when it cannot be measured.
std::vector<int> CoverCheck::Impl::measure_lifted_indices() {
  try {
    RosyField lifted{1, std::vector<double>(cover.num_faces())};
    std::vector<double> transport, defects;
    bool colocated = true;
    for (int p = 0; p < cover.num_vertices() && colocated; ++p)
      colocated = cover.position(p) == base.position((*base_vertex)[p]);
    if (colocated) {
      colocated_lifted_geometry(lifted, transport, defects);
    } else {
      const FaceFrames frames = face_frames(cover);
      lifted = lifted_field(base, base_frames, field, cover, frames, *base_face, *direction);
      transport = edge_transport(cover, frames);
      defects = angle_defects(cover);
    }
    const EdgeMatching m = principal_matching(cover, transport, lifted);
    transport = {};
    std::vector<int> index = vertex_index_k(cover, m, defects);
    r.lifted_indices = true;
    return index;
  } catch (const Error& e) {
    fail.add(std::string("the lifted field on the cover cannot be measured: ") + e.what());
    return {};
  }
}

// Each cover vertex over a base vertex of index k/N has lifted index (k - N)/gcd(k, N) + 1.
void CoverCheck::Impl::check_lifted_indices(const std::vector<int>& lifted) {
  if (!r.lifted_indices) return;
  const int N = field.N;
  for (int p = 0; p < cover.num_vertices(); ++p) {
    const int v = (*base_vertex)[p], kv = k[v];
    const int want = (kv - N) / std::gcd(kv, N) + 1;
    if (lifted[p] != want) {
      fail.add("cover vertex " + to_string(p) + " over base vertex " + to_string(v) + " (index " + index_string(kv, N) +
               ") has lifted index " + to_string(lifted[p]) + " but (k - N)/gcd(k, N) + 1 = " + to_string(want));
      r.lifted_indices = false;
    }
  }
}

// One RamificationCheck per singular base vertex: its cover vertices and measured indices.
void CoverCheck::Impl::list_ramification(const std::vector<int>& lifted) {
  const int N = field.N, ncv = cover.num_vertices();
  const std::vector<int>& bv = *base_vertex;
  std::vector<int> first(base.num_vertices() + 1, 0);
  for (int p = 0; p < ncv; ++p) ++first[bv[p] + 1];
  for (int v = 0; v < base.num_vertices(); ++v) first[v + 1] += first[v];
  std::vector<int> by_base(ncv), fill(first.begin(), first.end() - 1);
  for (int p = 0; p < ncv; ++p) by_base[fill[bv[p]]++] = p;
  for (int v = 0; v < base.num_vertices(); ++v) {
    if (k[v] == 0) continue;
    RamificationCheck c;
    c.base_vertex = v;
    c.k = k[v];
    c.preimages = preimages[v];
    c.expected_preimages = std::gcd(k[v], N);
    c.e = N / c.expected_preimages;
    c.expected_lifted_index = (k[v] - N) / c.expected_preimages + 1;
    for (int i = first[v]; i < first[v + 1]; ++i) {
      c.cover_vertices.push_back(by_base[i]);
      if (!lifted.empty()) c.lifted_index.push_back(lifted[by_base[i]]);
    }
    r.ramification.push_back(std::move(c));
  }
}

CoverCheck::CoverCheck(const SurfaceMesh& base, const RosyField& field, const SurfaceMesh& cover,
                       const std::vector<int>& base_face, const std::vector<int>& direction,
                       const std::vector<int>& base_vertex)
    : impl_(std::make_unique<Impl>(base, field, cover)) {
  impl_->base_face = &base_face;
  impl_->direction = &direction;
  impl_->base_vertex = &base_vertex;
}

CoverCheck::CoverCheck(const SurfaceMesh& base, const RosyField& field, const BranchedCover& cover)
    : impl_(std::make_unique<Impl>(base, field, cover.mesh)) {
  impl_->own_base_face = cover_face_base_faces(cover);
  impl_->own_direction = cover_face_directions(cover);
  impl_->base_face = &impl_->own_base_face;
  impl_->direction = &impl_->own_direction;
  impl_->base_vertex = &cover.base_vertex;
}

CoverCheck::~CoverCheck() = default;

void CoverCheck::check_structure() {
  Impl& I = *impl_;
  I.r.N = I.field.N;
  I.r.chi_base = I.base.euler_characteristic();
  I.r.faces = I.cover.num_faces();
  I.r.vertices = I.cover.num_vertices();
  I.r.edges = I.cover.num_edges();
  if (!I.check_sizes()) return;
  I.measure_base_indices();
  if (!I.check_closed_and_orientable() || !I.check_covering_map() || !I.check_manifold()) return;
  I.measure_topology();
  I.check_preimages();
  I.check_riemann_hurwitz();
  I.structure_ok = true;
}

void CoverCheck::check_lifted() {
  Impl& I = *impl_;
  if (!I.structure_ok) return;
  const std::vector<int> lifted = I.measure_lifted_indices();
  I.check_lifted_indices(lifted);
  I.list_ramification(lifted);
}

CoverReport CoverCheck::take_report() {
  Impl& I = *impl_;
  if (I.fail.count > kMaxListedFailures)
    I.r.failures.push_back("... and " + to_string(I.fail.count - kMaxListedFailures) + " more failures");
  return std::move(I.r);
}

CoverReport check_cover(const SurfaceMesh& base, const RosyField& field, const SurfaceMesh& cover,
                        const std::vector<int>& base_face, const std::vector<int>& direction,
                        const std::vector<int>& base_vertex) {
  CoverCheck c(base, field, cover, base_face, direction, base_vertex);
  c.check_structure();
  c.check_lifted();
  return c.take_report();
}

void throw_unless_verified(const CoverReport& r) {
  if (!r.ok())
    throw CoverError("the cover failed verification: " + r.failures.front() +
                     (r.failures.size() > 1 ? " (" + to_string(r.failures.size()) + " failures in all)" : ""));
}

CoverReport verify_cover(const SurfaceMesh& base, const RosyField& field, const BranchedCover& cover) {
  CoverCheck c(base, field, cover);
  c.check_structure();
  c.check_lifted();
  CoverReport r = c.take_report();
  throw_unless_verified(r);
  return r;
}

}  // namespace bcs
