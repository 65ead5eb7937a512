#include "core/cover/verify_cover.h"

#include <numbers>
#include <numeric>
#include <string>

#include "core/common/error.h"
#include "core/field/face_frames.h"
#include "core/field/matching.h"
#include "core/field/singularities.h"
#include "core/field/transport.h"
#include "core/mesh/geometry.h"
#include "core/mesh/topology.h"

namespace bcs {

namespace {

using std::to_string;

// Failures are capped per kind so a badly broken cover gives a readable report.
struct Failures {
  std::vector<std::string>& out;
  int count = 0;
  void add(const std::string& s) {
    if (count++ < 20) out.push_back(s);
  }
};

bool check_sizes(const SurfaceMesh& base, const RosyField& field, const SurfaceMesh& cover,
                 const std::vector<int>& base_face, const std::vector<int>& direction,
                 const std::vector<int>& base_vertex, Failures& fail) {
  const int N = field.N;
  const long long expected_faces = static_cast<long long>(N) * base.num_faces();
  bool ok = true;
  auto bad = [&](const std::string& s) { fail.add(s); ok = false; };
  if (static_cast<int>(field.angle.size()) != base.num_faces())
    bad("the field has " + to_string(field.angle.size()) + " faces but the base has " + to_string(base.num_faces()));
  if (cover.num_faces() != expected_faces)
    bad("the cover has " + to_string(cover.num_faces()) + " faces but an " + to_string(N) + "-fold cover of " +
        to_string(base.num_faces()) + " faces needs " + to_string(expected_faces));
  if (static_cast<int>(base_face.size()) != cover.num_faces() || static_cast<int>(direction.size()) != cover.num_faces())
    bad("the map lists " + to_string(base_face.size()) + " faces but the cover has " + to_string(cover.num_faces()));
  if (static_cast<int>(base_vertex.size()) != cover.num_vertices())
    bad("the map lists " + to_string(base_vertex.size()) + " vertices but the cover has " +
        to_string(cover.num_vertices()));
  if (!ok) return false;
  for (size_t f = 0; f < base_face.size(); ++f)
    if (base_face[f] < 0 || base_face[f] >= base.num_faces() || direction[f] < 0 || direction[f] >= N) {
      bad("cover face " + to_string(f) + " maps to base face " + to_string(base_face[f]) + " with direction " +
          to_string(direction[f]) + ", out of range (" + to_string(base.num_faces()) + " faces, N = " +
          to_string(N) + ")");
      break;
    }
  for (size_t p = 0; p < base_vertex.size(); ++p)
    if (base_vertex[p] < 0 || base_vertex[p] >= base.num_vertices()) {
      bad("cover vertex " + to_string(p) + " maps to base vertex " + to_string(base_vertex[p]) + ", out of range");
      break;
    }
  return ok;
}

}  // namespace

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
  std::vector<int> k, preimages;

  Impl(const SurfaceMesh& b, const RosyField& f, const SurfaceMesh& c) : base(b), field(f), cover(c) {}
};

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
  CoverReport& r = I.r;
  Failures& fail = I.fail;
  const SurfaceMesh &base = I.base, &cover = I.cover;
  const RosyField& field = I.field;
  const std::vector<int>&base_face = *I.base_face, &direction = *I.direction, &base_vertex = *I.base_vertex;
  const int N = field.N;
  r.N = N;
  r.chi_base = base.euler_characteristic();
  r.faces = cover.num_faces();
  r.vertices = cover.num_vertices();
  r.edges = cover.num_edges();
  if (!check_sizes(base, field, cover, base_face, direction, base_vertex, fail)) return;

  // Base quantities: the matching the cover must follow and the indices the formulas use.
  I.base_frames = face_frames(base);
  I.base_transport = edge_transport(base, I.base_frames);
  const EdgeMatching base_matching = principal_matching(base, I.base_transport, field);
  I.k = vertex_index_k(base, base_matching, angle_defects(base));
  const std::vector<int>& k = I.k;

  const int ncf = cover.num_faces(), ncv = cover.num_vertices(), nch = cover.num_halfedges();
  // Closed and orientable: every halfedge glued to one that runs the other way.
  r.closed = true;
  r.orientable = true;
  for (int h = 0; h < nch; ++h) {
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
  if (!r.closed || !r.orientable) return;

  // Covering map, face for face, with orientation and matched directions.
  r.covering_map = true;
  {
    std::vector<bool> carried(static_cast<size_t>(base.num_faces()) * N, false);
    for (int cf = 0; cf < ncf && r.covering_map; ++cf) {
      const int f = base_face[cf];
      const size_t slot = static_cast<size_t>(f) * N + direction[cf];
      if (carried[slot]) {
        fail.add("direction " + to_string(direction[cf]) + " of base face " + to_string(f) +
                 " is carried by two cover faces (one is " + to_string(cf) + ")");
        r.covering_map = false;
      }
      carried[slot] = true;
      for (int i = 0; i < 3 && r.covering_map; ++i) {
        const int H = 3 * cf + i, h = 3 * f + i;
        if (base_vertex[cover.tail(H)] != base.tail(h)) {
          fail.add("corner " + to_string(i) + " of cover face " + to_string(cf) + " lies over base vertex " +
                   to_string(base_vertex[cover.tail(H)]) + " but corner " + to_string(i) + " of base face " +
                   to_string(f) + " is base vertex " + to_string(base.tail(h)));
          r.covering_map = false;
          break;
        }
        const int T = cover.twin(H), t = base.twin(h);
        const int g = base_face[SurfaceMesh::face_of(T)];
        if (t < 0 || g != SurfaceMesh::face_of(t) || SurfaceMesh::corner_of(T) != SurfaceMesh::corner_of(t)) {
          fail.add("cover halfedge " + to_string(H) + " over base halfedge " + to_string(h) +
                   " is glued to a cover halfedge over base halfedge " + to_string(3 * g + SurfaceMesh::corner_of(T)) +
                   ", not over its base twin " + to_string(t));
          r.covering_map = false;
          break;
        }
        const int want = (direction[cf] + base_matching.crossing_gap(base, h)) % N;
        if (direction[SurfaceMesh::face_of(T)] != want) {
          fail.add("cover face " + to_string(cf) + " (direction " + to_string(direction[cf]) + " of base face " +
                   to_string(f) + ") is glued to direction " + to_string(direction[SurfaceMesh::face_of(T)]) +
                   " of base face " + to_string(g) + " but the field matches it to direction " + to_string(want));
          r.covering_map = false;
        }
      }
    }
  }
  if (!r.covering_map) return;

  // Manifold vertex links: the corners of each cover vertex form exactly one fan.
  r.manifold = true;
  std::vector<int> corners(ncv, 0);
  for (int h = 0; h < nch; ++h) ++corners[cover.tail(h)];
  for (int p = 0; p < ncv; ++p) {
    const int h0 = cover.vertex_halfedge(p);
    if (h0 < 0) {
      fail.add("cover vertex " + to_string(p) + " is used by no face");
      r.manifold = false;
      continue;
    }
    int steps = 0, h = h0;
    do {
      h = cover.rotate_ccw(h);
      ++steps;
    } while (h >= 0 && h != h0 && steps <= corners[p]);
    if (h != h0 || steps != corners[p]) {
      fail.add("cover vertex " + to_string(p) + " (over base vertex " + to_string(base_vertex[p]) + ") has " +
               to_string(corners[p]) + " corners but its fan closes after " + to_string(steps) +
               ": not a manifold vertex");
      r.manifold = false;
    }
  }
  if (!r.manifold) return;

  // Topology: chi, components through glued edges, genus of each.
  r.chi_cover = cover.euler_characteristic();
  {
    int nc = 0;
    const std::vector<int> comp = face_components(cover, &nc);
    std::vector<long long> chi(nc, 0);
    for (int f = 0; f < ncf; ++f) ++chi[comp[f]];
    for (int e = 0; e < cover.num_edges(); ++e) --chi[comp[SurfaceMesh::face_of(cover.edge_halfedge(e))]];
    for (int p = 0; p < ncv; ++p) ++chi[comp[SurfaceMesh::face_of(cover.vertex_halfedge(p))]];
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

  // Preimages and corner counts per base vertex.
  std::vector<int>& preimages = I.preimages;
  preimages.assign(base.num_vertices(), 0);
  for (int p = 0; p < ncv; ++p) ++preimages[base_vertex[p]];
  std::vector<int> valence(base.num_vertices(), 0);
  for (int h = 0; h < base.num_halfedges(); ++h) ++valence[base.tail(h)];
  for (int v = 0; v < base.num_vertices(); ++v) {
    const int d = std::gcd(k[v], N);
    if (preimages[v] != d)
      fail.add("base vertex " + to_string(v) + " (index " + index_string(k[v], N) + ") has " +
               to_string(preimages[v]) + " preimages but gcd(k, N) = " + to_string(d));
  }
  for (int p = 0; p < ncv; ++p) {
    const int v = base_vertex[p];
    const int e = N / std::gcd(k[v], N);
    if (corners[p] != e * valence[v])
      fail.add("cover vertex " + to_string(p) + " over base vertex " + to_string(v) + " has " + to_string(corners[p]) +
               " corners but e x valence = " + to_string(e) + " x " + to_string(valence[v]));
  }

  // Riemann-Hurwitz, both sides.
  {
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
    const int base_components = count_components(base);
    if (r.components == 1 && base_components == 1 && first_order) {
      const long long two_g = static_cast<long long>(N) * (2 - r.chi_base) + static_cast<long long>(singular - 2) * (N - 1);
      r.handles_formula = static_cast<int>(two_g / 2);
      if (two_g % 2 != 0 || *r.handles_formula != r.handles)
        fail.add("the cover has " + to_string(r.handles) + " handles but N g(S) + (S/2 - 1)(N - 1) = " +
                 to_string(two_g) + "/2");
    }
  }

  I.structure_ok = true;
}

void CoverCheck::check_lifted() {
  Impl& I = *impl_;
  if (!I.structure_ok) return;
  CoverReport& r = I.r;
  Failures& fail = I.fail;
  const SurfaceMesh &base = I.base, &cover = I.cover;
  const RosyField& field = I.field;
  const std::vector<int>&base_face = *I.base_face, &direction = *I.direction, &base_vertex = *I.base_vertex;
  const FaceFrames& base_frames = I.base_frames;
  const std::vector<double>& base_transport = I.base_transport;
  const std::vector<int>&k = I.k, &preimages = I.preimages;
  const int N = field.N;
  const int ncf = cover.num_faces(), ncv = cover.num_vertices(), nch = cover.num_halfedges();
  // Lifted index: the N = 1 field the cover carries, measured on the cover itself.
  std::vector<int> lifted;
  try {
    RosyField lifted_field{1, std::vector<double>(ncf)};
    std::vector<double> transport, defects;
    // The construction puts every cover vertex at its base vertex, and the covering map
    // (checked above) puts corner i of each cover face over corner i of its base face: then
    // each cover face is its base face exactly, and its frame, the transport across its edges
    // and its corner angles are the base's, looked up instead of recomputed (the same
    // functions of the same coordinates). A cover whose vertices were moved is measured from
    // its own geometry.
    bool colocated = true;
    for (int p = 0; p < ncv && colocated; ++p) colocated = cover.position(p) == base.position(base_vertex[p]);
    if (colocated) {
      for (int cf = 0; cf < ncf; ++cf)
        lifted_field.angle[cf] =
            tangent_angle(base_frames, base_face[cf], rosy_direction(base_frames, field, base_face[cf], direction[cf]));
      const auto base_halfedge = [&](int H) { return 3 * base_face[SurfaceMesh::face_of(H)] + SurfaceMesh::corner_of(H); };
      transport.resize(cover.num_edges());
      for (int e = 0; e < cover.num_edges(); ++e)
        transport[e] = crossing_transport(base, base_transport, base_halfedge(cover.edge_halfedge(e)));
      std::vector<double> base_corner(base.num_halfedges());
      for (int h = 0; h < base.num_halfedges(); ++h) base_corner[h] = corner_angle(base, h);
      defects.assign(ncv, 2 * std::numbers::pi);
      for (int H = 0; H < nch; ++H) defects[cover.tail(H)] -= base_corner[base_halfedge(H)];
    } else {
      const FaceFrames frames = face_frames(cover);
      for (int cf = 0; cf < ncf; ++cf)
        lifted_field.angle[cf] =
            tangent_angle(frames, cf, rosy_direction(base_frames, field, base_face[cf], direction[cf]));
      transport = edge_transport(cover, frames);
      defects = angle_defects(cover);
    }
    const EdgeMatching m = principal_matching(cover, transport, lifted_field);
    transport = {};
    lifted = vertex_index_k(cover, m, defects);  // checks sum = chi(B)
    r.lifted_indices = true;
  } catch (const Error& e) {
    fail.add(std::string("the lifted field on the cover cannot be measured: ") + e.what());
  }
  if (r.lifted_indices) {
    for (int p = 0; p < ncv; ++p) {
      const int kv = k[base_vertex[p]];
      const int want = (kv - N) / std::gcd(kv, N) + 1;
      if (lifted[p] != want) {
        fail.add("cover vertex " + to_string(p) + " over base vertex " + to_string(base_vertex[p]) + " (index " +
                 index_string(kv, N) + ") has lifted index " + to_string(lifted[p]) + " but (k - N)/gcd(k, N) + 1 = " +
                 to_string(want));
        r.lifted_indices = false;
      }
    }
  }
  std::vector<int> first(base.num_vertices() + 1, 0);
  for (int p = 0; p < ncv; ++p) ++first[base_vertex[p] + 1];
  for (int v = 0; v < base.num_vertices(); ++v) first[v + 1] += first[v];
  std::vector<int> by_base(ncv), fill(first.begin(), first.end() - 1);
  for (int p = 0; p < ncv; ++p) by_base[fill[base_vertex[p]]++] = p;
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
  if (fail.count > 20) r.failures.push_back("... and " + to_string(fail.count - 20) + " more failures");
}

CoverReport CoverCheck::take_report() { return std::move(impl_->r); }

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
