#include "core/cover/verify_cover.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <numeric>
#include <string>

#include "core/common/error.h"
#include "core/cover/lifted_field.h"
#include "core/field/base_geometry.h"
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
  EdgeMatching base_matching;
  std::vector<int> k, preimages, corners;

  // The base's geometry: the caller's (shared, read only) or measured here.
  std::shared_ptr<const BaseGeometry> own_geometry;
  const BaseGeometry* geometry = nullptr;

  Impl(const SurfaceMesh& b, const RosyField& f, const SurfaceMesh& c, const BaseGeometry* g)
      : base(b), field(f), cover(c), geometry(g) {}

  bool check_sizes();
  void measure_base_indices();
  bool check_closed_and_orientable();
  bool check_covering_map();
  bool check_manifold();
  void measure_topology();
  void check_preimages();
  void check_riemann_hurwitz();

  std::vector<int> measure_lifted_indices();
  std::vector<int> colocated_lifted_indices();
  bool report_covering_face(int cf, bool twice, const std::vector<int>& gap);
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
  // One unsigned comparison per id finds the negative ones too; the loops stop at the first.
  const unsigned nbf = base.num_faces(), nbv = base.num_vertices(), n = N;
  const std::vector<int>&bf = *base_face, &dir = *direction, &bv = *base_vertex;
  for (size_t f = 0; f < bf.size(); ++f)
    if (static_cast<unsigned>(bf[f]) >= nbf || static_cast<unsigned>(dir[f]) >= n) {
      bad("cover face " + to_string(f) + " maps to base face " + to_string(bf[f]) + " with direction " +
          to_string(dir[f]) + ", out of range (" + to_string(base.num_faces()) + " faces, N = " + to_string(N) + ")");
      break;
    }
  for (size_t p = 0; p < bv.size(); ++p)
    if (static_cast<unsigned>(bv[p]) >= nbv) {
      bad("cover vertex " + to_string(p) + " maps to base vertex " + to_string(bv[p]) + ", out of range");
      break;
    }
  return ok;
}

// The base's side: the matching the cover must follow and the indices the formulas use.
void CoverCheck::Impl::measure_base_indices() {
  if (!geometry) {
    own_geometry = measure_base_geometry(base);
    geometry = own_geometry.get();
  }
  base_matching = principal_matching(base, geometry->transport, field);
  k = vertex_index_k(base, base_matching, geometry->defects);
}

namespace {
constexpr int kNextCorner[3] = {1, 2, 0};
constexpr int kPrevCorner[3] = {2, 0, 1};
// Face of a halfedge id known to be >= 0: unsigned division by 3 is a multiply and a shift.
inline int face_of(int h) { return static_cast<int>(static_cast<unsigned>(h) / 3u); }
}  // namespace

// Closed and orientable: every halfedge glued to one that runs the other way.
bool CoverCheck::Impl::check_closed_and_orientable() {
  r.closed = true;
  r.orientable = true;
  const std::vector<std::array<int, 3>>& tri = cover.triangles();
  const std::vector<int>& twin = cover.twins();
  for (int f = 0; f < cover.num_faces(); ++f)
    for (int i = 0; i < 3; ++i) {
      const int h = 3 * f + i, t = twin[h];
      if (t < 0) {
        if (r.closed) fail.add("cover halfedge " + to_string(h) + " is not glued: the cover is not closed");
        r.closed = false;
        continue;
      }
      // tail(t) = head(h) and head(t) = tail(h), compared once per mutual pair (at its smaller id)
      const int tf = face_of(t), tc = t - 3 * tf;
      if (twin[t] != h || (h < t && (tri[tf][tc] != tri[f][kNextCorner[i]] || tri[tf][kNextCorner[tc]] != tri[f][i]))) {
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
// Each face is tested in one pass of comparisons; a face that fails one is gone through
// again, check by check in that order, for the message of its first failure.
bool CoverCheck::Impl::check_covering_map() {
  const int N = field.N;
  const std::vector<int>&bf = *base_face, &dir = *direction, &bv = *base_vertex;
  const auto &ctri = cover.triangles(), &btri = base.triangles();
  const std::vector<int>&ctwin = cover.twins(), &btwin = base.twins();
  // The gap of each base crossing, once per base halfedge rather than once per cover one.
  std::vector<int> gap(base.num_halfedges());
  for (int h = 0; h < base.num_halfedges(); ++h) gap[h] = btwin[h] < 0 ? 0 : base_matching.crossing_gap(base, h);
  std::vector<std::uint64_t> carried((static_cast<size_t>(base.num_faces()) * N + 63) / 64, 0);  // a bit per (f, d)
  r.covering_map = true;
  for (int cf = 0; cf < cover.num_faces(); ++cf) {
    const int f = bf[cf], d = dir[cf];
    const size_t slot = static_cast<size_t>(f) * N + d;
    const bool twice = carried[slot >> 6] >> (slot & 63) & 1;
    carried[slot >> 6] |= std::uint64_t{1} << (slot & 63);
    bool ok = !twice;
    const std::array<int, 3>&ct = ctri[cf], &bt = btri[f];
    ok = ok && bv[ct[0]] == bt[0] && bv[ct[1]] == bt[1] && bv[ct[2]] == bt[2];
    for (int i = 0; i < 3 && ok; ++i) {
      const int T = ctwin[3 * cf + i], Tf = face_of(T);  // T >= 0: the cover is closed (checked before)
      int want = d + gap[3 * f + i];  // both in [0, N): mod N by one subtraction
      if (want >= N) want -= N;
      ok = 3 * bf[Tf] + (T - 3 * Tf) == btwin[3 * f + i] && dir[Tf] == want;
    }
    if (!ok && !report_covering_face(cf, twice, gap)) return r.covering_map = false;
  }
  return r.covering_map;
}

// The checks of one cover face in their order, the first that fails added (false then).
bool CoverCheck::Impl::report_covering_face(int cf, bool twice, const std::vector<int>& gap) {
  const int N = field.N;
  const std::vector<int>&bf = *base_face, &dir = *direction, &bv = *base_vertex;
  const auto &ctri = cover.triangles(), &btri = base.triangles();
  const std::vector<int>&ctwin = cover.twins(), &btwin = base.twins();
  const int f = bf[cf];
  if (twice) {
    fail.add("direction " + to_string(dir[cf]) + " of base face " + to_string(f) + " is carried by two cover faces (one is " +
             to_string(cf) + ")");
    return false;
  }
  for (int i = 0; i < 3; ++i) {
    const int H = 3 * cf + i, h = 3 * f + i;
    if (bv[ctri[cf][i]] != btri[f][i]) {
      fail.add("corner " + to_string(i) + " of cover face " + to_string(cf) + " lies over base vertex " +
               to_string(bv[ctri[cf][i]]) + " but corner " + to_string(i) + " of base face " + to_string(f) +
               " is base vertex " + to_string(btri[f][i]));
      return false;
    }
    const int T = ctwin[H], t = btwin[h];
    const int Tf = T / 3, Tc = T - 3 * Tf;
    const int g = bf[Tf];
    if (t < 0 || 3 * g + Tc != t) {
      fail.add("cover halfedge " + to_string(H) + " over base halfedge " + to_string(h) +
               " is glued to a cover halfedge over base halfedge " + to_string(3 * g + Tc) + ", not over its base twin " +
               to_string(t));
      return false;
    }
    int want = dir[cf] + gap[h];
    if (want >= N) want -= N;
    if (dir[Tf] != want) {
      fail.add("cover face " + to_string(cf) + " (direction " + to_string(dir[cf]) + " of base face " + to_string(f) +
               ") is glued to direction " + to_string(dir[Tf]) + " of base face " + to_string(g) +
               " but the field matches it to direction " + to_string(want));
      return false;
    }
  }
  return true;
}

// Manifold vertex links: the corners of each cover vertex form exactly one fan. The fans are
// walked in halfedge order, each from the first corner of its vertex met, so that one walk
// reads the faces the walks before it read (faster than walking them in vertex order).
bool CoverCheck::Impl::check_manifold() {
  const int ncv = cover.num_vertices();
  const std::vector<std::array<int, 3>>& tri = cover.triangles();
  const std::vector<int>& twin = cover.twins();
  r.manifold = true;
  corners.assign(ncv, 0);
  for (const auto& t : tri) ++corners[t[0]], ++corners[t[1]], ++corners[t[2]];
  for (int p = 0; p < ncv; ++p)
    if (corners[p] == 0) {
      fail.add("cover vertex " + to_string(p) + " is used by no face");
      r.manifold = false;
    }
  std::vector<char> walked(ncv, 0);
  for (int f = 0; f < cover.num_faces(); ++f)
    for (int i = 0; i < 3; ++i) {
      const int p = tri[f][i];
      if (walked[p]) continue;
      walked[p] = 1;
      const int h0 = 3 * f + i;
      int turns = 0, h = h0;
      do {  // rotate_ccw: the twin of the previous halfedge of the face
        const int q = 3 * face_of(h);
        h = twin[q + kPrevCorner[h - q]];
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
  if (nc == 1) {
    chi[0] = r.chi_cover;
  } else {  // each edge counted at its canonical (smaller) halfedge, in face order
    const std::vector<int>& twin = cover.twins();
    for (int f = 0; f < cover.num_faces(); ++f) {
      long long& c = chi[comp[f]];
      ++c;
      for (int h = 3 * f; h < 3 * f + 3; ++h) c -= twin[h] < 0 || h < twin[h];
    }
    for (int p = 0; p < cover.num_vertices(); ++p) ++chi[comp[SurfaceMesh::face_of(cover.vertex_halfedge(p))]];
  }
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

// The lifted index on a colocated cover, from the base's geometry. The construction puts every
// cover vertex at its base vertex, and the covering map (checked) puts corner i of each cover
// face over corner i of its base face: each cover face is then its base face exactly, with its
// frame, the transport across its edges and its corner angles. The lifted field's principal
// rotation across a cover edge is the wrap to (-pi, pi] of the base's principal rotation
// across the edge below plus 2 pi/N times j, j = turns + d' - d (the base's turns across it, the
// directions d, d' either side), and the covering map checked that d' - d is the base's gap,
// -turns mod N: j is a multiple of N, and the rotation is the base's, wrapped. So vertex_index_k
// on the cover (N = 1) sums, at each cover vertex, over its own corners (its faces, from the
// cover's triangles): the corner's angle (in the defect) and the rotation across the edge
// before it (from face(h) to the next face counter-clockwise), both per base halfedge; then its
// index is the whole number of turns those make, checked to be whole (within 1e-7 rad), and
// the indices' sum is checked against chi of the cover (Poincare-Hopf). The numbers are those
// vertex_index_k would give on the lifted field, without its per-cover-edge matching.
std::vector<int> CoverCheck::Impl::colocated_lifted_indices() {
  constexpr double kTwoPi = 2 * std::numbers::pi;
  const std::vector<int>& bf = *base_face;
  // Per base halfedge h: the rotation of the crossing prev(h) minus the corner angle at h,
  // and the N = 1 field's turns across it (nonzero only for a rotation of exactly +-pi).
  const int nbh = base.num_halfedges();
  std::vector<double> w(nbh);
  std::vector<int> turns(nbh, 0);
  bool any_turns = false;
  for (int h = 0; h < nbh; ++h) {
    const int c = SurfaceMesh::prev(h);
    if (base.twin(c) < 0) throw CoverError("the base is open at halfedge " + to_string(c));
    const double d = wrap_pi(base_matching.crossing_rotation(base, c));
    turns[h] = static_cast<int>(std::round(d / kTwoPi));
    any_turns = any_turns || turns[h] != 0;
    w[h] = d - geometry->corner_angle[h];  // vertex_index_k adds rotation + 2 pi turns = d
  }
  const int ncv = cover.num_vertices();
  std::vector<double> raw(ncv, kTwoPi);
  std::vector<int> vertex_turns(any_turns ? ncv : 0, 0);
  const std::vector<std::array<int, 3>>& tri = cover.triangles();
  for (int cf = 0; cf < cover.num_faces(); ++cf) {
    const int h = 3 * bf[cf];
    const std::array<int, 3>& t = tri[cf];
    raw[t[0]] += w[h];
    raw[t[1]] += w[h + 1];
    raw[t[2]] += w[h + 2];
    if (any_turns)
      for (int i = 0; i < 3; ++i) vertex_turns[t[i]] += turns[h + i];
  }
  std::vector<int> index(ncv);
  long long total = 0;
  for (int p = 0; p < ncv; ++p) {
    const double q = raw[p] / kTwoPi;
    const double m = static_cast<double>(static_cast<long long>(q + (q < 0 ? -0.5 : 0.5)));  // std::round, inline
    if (std::abs(raw[p] - kTwoPi * m) > 1e-7)
      throw InternalError("index of cover vertex " + to_string(p) + " is not whole (residual " +
                          to_string(raw[p] - kTwoPi * m) + " rad): transport or defects are inconsistent");
    index[p] = static_cast<int>(m) - (any_turns ? vertex_turns[p] : 0);
    total += index[p];
  }
  if (total != cover.euler_characteristic())
    throw InternalError("Poincare-Hopf fails on the cover: lifted indices sum to " + to_string(total) + " but chi = " +
                        to_string(cover.euler_characteristic()));
  return index;
}

// Lifted index: the N = 1 field the cover carries, measured on the cover itself with
// principal matching (vertex_index_k checks Poincare-Hopf on the cover). A colocated cover is
// measured from the base's geometry, above; a cover whose vertices were moved (a realization)
// from its own, with the field pushed forward onto each moved face (lifted_field.h). Empty
// when it cannot be measured.
std::vector<int> CoverCheck::Impl::measure_lifted_indices() {
  try {
    bool colocated = true;
    for (int p = 0; p < cover.num_vertices() && colocated; ++p)
      colocated = cover.position(p) == base.position((*base_vertex)[p]);
    std::vector<int> index;
    if (colocated) {
      index = colocated_lifted_indices();
    } else {
      const FaceFrames frames = face_frames(cover);
      const RosyField lifted = lifted_field(base, geometry->frames, field, cover, frames, *base_face, *direction);
      const EdgeMatching m = principal_matching(cover, edge_transport(cover, frames), lifted);
      index = vertex_index_k(cover, m, angle_defects(cover));
    }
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
                       const std::vector<int>& base_vertex, const BaseGeometry* base_geometry)
    : impl_(std::make_unique<Impl>(base, field, cover, base_geometry)) {
  impl_->base_face = &base_face;
  impl_->direction = &direction;
  impl_->base_vertex = &base_vertex;
}

CoverCheck::CoverCheck(const SurfaceMesh& base, const RosyField& field, const BranchedCover& cover,
                       const BaseGeometry* base_geometry)
    : impl_(std::make_unique<Impl>(base, field, cover.mesh, base_geometry)) {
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

CoverReport verify_cover(const SurfaceMesh& base, const RosyField& field, const BranchedCover& cover,
                         const BaseGeometry* base_geometry) {
  CoverCheck c(base, field, cover, base_geometry);
  c.check_structure();
  c.check_lifted();
  CoverReport r = c.take_report();
  throw_unless_verified(r);
  return r;
}

}  // namespace bcs
