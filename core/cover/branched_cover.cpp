#include "core/cover/branched_cover.h"

#include <array>
#include <numeric>
#include <string>

#include "core/common/error.h"

namespace bcs {

namespace {

// Components of the cover from the base's dual graph and the layer gaps alone: along a dual
// spanning tree layer l of f is joined to layer l + phase_g - phase_f of g; every other edge
// closes a loop whose total shift z joins layers z apart, so a base component whose loops
// have shifts generating d Z_N carries d cover components, (l - phase_f) mod d.
void label_components(const SurfaceMesh& base, const CutGraph& cut, BranchedCover& cover) {
  const int nf = base.num_faces(), N = cut.N;
  cover.phase.assign(nf, 0);
  cover.base_component.assign(nf, -1);
  std::vector<int> order;
  order.reserve(nf);
  int total = 0;
  for (int s = 0; s < nf; ++s) {
    if (cover.base_component[s] >= 0) continue;
    const int c = static_cast<int>(cover.component_modulus.size());
    int d = N;
    cover.base_component[s] = c;
    const size_t begin = order.size();
    order.push_back(s);
    for (size_t q = begin; q < order.size(); ++q) {
      const int f = order[q];
      for (int i = 0; i < 3; ++i) {
        const int h = SurfaceMesh::halfedge(f, i);
        const int g = SurfaceMesh::face_of(base.twin(h));
        const int shifted = (cover.phase[f] + cut.crossing_layer_gap(base, h)) % N;
        if (cover.base_component[g] < 0) {
          cover.base_component[g] = c;
          cover.phase[g] = shifted;
          order.push_back(g);
        } else {
          d = std::gcd(d, ((shifted - cover.phase[g]) % N + N) % N);
        }
      }
    }
    cover.component_modulus.push_back(d);
    cover.component_first.push_back(total);
    total += d;
  }
  cover.num_components = total;
}

}  // namespace

int BranchedCover::component(int cf) const {
  const int f = base_face(cf), c = base_component[f];
  return component_first[c] + ((layer(cf) - phase[f]) % N + N) % N % component_modulus[c];
}

std::vector<int> BranchedCover::cover_vertices_over(int v) const {
  std::vector<int> out;
  for (int c = 0; c < lift_count[v]; ++c)
    out.push_back(regular_rank[v] >= 0 ? c * regular_count + regular_rank[v] : ramified_first[v] + c);
  return out;
}

namespace {

// The steps of build_cover: the fans' shifts and lift counts, the vertex layout of the header,
// the layers stitched, the positions, the ramification list. `gap` and `shift` are per base
// halfedge.

// Per base halfedge: the layer shift accumulated walking the fan of its tail from
// vertex_halfedge(tail), and per base vertex its lift count gcd(shift around it, N).
std::vector<int> fan_shifts(const SurfaceMesh& base, const std::vector<int>& gap, const std::vector<int>& k,
                            BranchedCover& cover) {
  const int N = cover.N, nv = base.num_vertices(), nh = base.num_halfedges();
  std::vector<int> shift(nh, -1);
  cover.lift_count.assign(nv, 0);
  for (int v = 0; v < nv; ++v) {
    const int h0 = base.vertex_halfedge(v);
    if (h0 < 0) throw CoverError("base vertex " + std::to_string(v) + " is used by no face: remove unused vertices");
    int h = h0, s = 0;
    do {
      if (h < 0) throw CoverError("the fan of base vertex " + std::to_string(v) + " is open: the base must be closed");
      shift[h] = s;
      const int p = SurfaceMesh::prev(h);
      s = (s + gap[p]) % N;
      h = base.twin(p);
    } while (h != h0);
    if (((s - k[v]) % N + N) % N != 0)
      throw InternalError("layers shift by " + std::to_string(s) + " around base vertex " + std::to_string(v) +
                          " but its index is " + std::to_string(k[v]) + "/" + std::to_string(N));
    cover.lift_count[v] = std::gcd(s, N);
  }
  for (int h = 0; h < nh; ++h)
    if (shift[h] < 0)
      throw CoverError("base vertex " + std::to_string(base.tail(h)) +
                       " has more than one fan of faces (a pinch vertex): the base must be a manifold");
  return shift;
}

// The vertex layout: regular vertices first, lift-major, then the lifts of each ramified one.
// Returns the number of cover vertices.
int lay_out_vertices(BranchedCover& cover) {
  const int N = cover.N, nv = static_cast<int>(cover.lift_count.size());
  cover.regular_rank.assign(nv, -1);
  cover.ramified_first.assign(nv, -1);
  int R = 0;
  for (int v = 0; v < nv; ++v)
    if (cover.lift_count[v] == N) cover.regular_rank[v] = R++;
  cover.regular_count = R;
  int ncv = N * R;
  for (int v = 0; v < nv; ++v)
    if (cover.lift_count[v] != N) {
      cover.ramified_first[v] = ncv;
      ncv += cover.lift_count[v];
    }
  return ncv;
}

// The faces of every layer with the lifts of their corners, and the twin of every cover
// halfedge (layer l glued to layer l + gap of the neighbouring face).
void stitch_layers(const SurfaceMesh& base, const std::vector<int>& gap, const std::vector<int>& shift,
                   const BranchedCover& cover, std::vector<std::array<int, 3>>& tris, std::vector<int>& twin) {
  const int N = cover.N, nf = base.num_faces(), nh = base.num_halfedges(), R = cover.regular_count;
  // Per base corner: the cover vertex it lifts to in the current layer, stepped once per
  // layer (lift + 1, wrapping after the vertex's lift count), cheaper than divisions.
  struct Corner {
    int id, stride, lift, lifts;
  };
  std::vector<Corner> corner(nh);
  for (int h = 0; h < nh; ++h) {
    const int v = base.tail(h), d = cover.lift_count[v];
    const int lift = (d - shift[h] % d) % d;  // lift of layer 0: (0 - shift) mod N mod d
    const bool regular = cover.regular_rank[v] >= 0;
    const int stride = regular ? R : 1;
    corner[h] = {(regular ? cover.regular_rank[v] : cover.ramified_first[v]) + lift * stride, stride, lift, d};
  }
  const long long ncf = static_cast<long long>(N) * nf;
  tris.reserve(ncf);
  twin.reserve(3 * ncf);
  const auto& btwin = base.twins();
  for (int l = 0; l < N; ++l) {
    for (int f = 0; f < nf; ++f) {
      std::array<int, 3> t;
      for (int i = 0; i < 3; ++i) {
        const int h = 3 * f + i;
        Corner& c = corner[h];
        t[i] = c.id;
        c.id += c.stride;
        if (++c.lift == c.lifts) {
          c.lift = 0;
          c.id -= c.lifts * c.stride;
        }
        int m = l + gap[h];
        if (m >= N) m -= N;
        twin.push_back(m * nh + btwin[h]);
      }
      tris.push_back(t);
    }
  }
}

// Every cover vertex at its base vertex, with its base vertex recorded.
std::vector<Vec3> colocated_positions(const SurfaceMesh& base, int num_cover_vertices, BranchedCover& cover) {
  const int N = cover.N, R = cover.regular_count;
  std::vector<Vec3> positions(num_cover_vertices);
  cover.base_vertex.resize(num_cover_vertices);
  for (int v = 0; v < base.num_vertices(); ++v) {
    if (cover.regular_rank[v] < 0) continue;
    for (int c = 0; c < N; ++c) {
      const int p = c * R + cover.regular_rank[v];
      positions[p] = base.position(v);
      cover.base_vertex[p] = v;
    }
  }
  for (int v = 0; v < base.num_vertices(); ++v)
    for (int c = 0; cover.regular_rank[v] < 0 && c < cover.lift_count[v]; ++c) {
      positions[cover.ramified_first[v] + c] = base.position(v);
      cover.base_vertex[cover.ramified_first[v] + c] = v;
    }
  return positions;
}

void list_ramification(const std::vector<int>& k, BranchedCover& cover) {
  for (int v = 0; v < static_cast<int>(k.size()); ++v) {
    if (k[v] == 0) continue;
    Ramification r;
    r.base_vertex = v;
    r.k = k[v];
    r.preimages = cover.lift_count[v];
    r.e = cover.N / cover.lift_count[v];
    r.cover_vertices = cover.cover_vertices_over(v);
    cover.ramification.push_back(std::move(r));
  }
}

}  // namespace

BranchedCover build_cover(const SurfaceMesh& base, const CutGraph& cut, const std::vector<int>& k) {
  const int N = cut.N, nf = base.num_faces(), nv = base.num_vertices(), nh = base.num_halfedges();
  if (static_cast<int>(cut.offset.size()) != nf || static_cast<int>(cut.layer_gap.size()) != base.num_edges() ||
      static_cast<int>(k.size()) != nv)
    throw InternalError("build_cover: the cut graph or the indices do not belong to this mesh");
  if (static_cast<long long>(N) * nh >= (1LL << 31) || static_cast<long long>(N) * nv >= (1LL << 31))
    throw CoverError("a " + std::to_string(N) + "-fold cover of " + std::to_string(nf) +
                     " faces has more halfedges than 32-bit ids can count: lower N or use a coarser mesh");

  BranchedCover cover;
  cover.N = N;
  cover.base_faces = nf;
  cover.offset = cut.offset;
  std::vector<int> gap(nh);
  for (int h = 0; h < nh; ++h) gap[h] = cut.crossing_layer_gap(base, h);
  const std::vector<int> shift = fan_shifts(base, gap, k, cover);
  const int ncv = lay_out_vertices(cover);
  std::vector<std::array<int, 3>> tris;
  std::vector<int> twin;
  stitch_layers(base, gap, shift, cover, tris, twin);
  std::vector<Vec3> positions = colocated_positions(base, ncv, cover);
  // The gluing is checked once, by verify_cover (mutual, opposite twins), not also here.
  cover.mesh = SurfaceMesh::from_gluing(std::move(positions), std::move(tris), std::move(twin), /*check_gluing=*/false);
  list_ramification(k, cover);
  label_components(base, cut, cover);
  return cover;
}

// Layer by layer (the ids' layout, without a division per face).
std::vector<int> cover_face_base_faces(const BranchedCover& cover) {
  std::vector<int> out(cover.mesh.num_faces());
  const int F = cover.base_faces;
  for (int cf = 0; cf < cover.mesh.num_faces(); cf += F)
    for (int f = 0; f < F && cf + f < cover.mesh.num_faces(); ++f) out[cf + f] = f;
  return out;
}

std::vector<int> cover_face_layers(const BranchedCover& cover) {
  std::vector<int> out(cover.mesh.num_faces());
  for (int cf = 0; cf < cover.mesh.num_faces(); ++cf) out[cf] = cover.layer(cf);
  return out;
}

std::vector<int> cover_face_directions(const BranchedCover& cover) {
  std::vector<int> out(cover.mesh.num_faces());
  const int F = cover.base_faces, N = cover.N;
  for (int cf = 0, l = 0; cf < cover.mesh.num_faces(); cf += F, ++l)
    for (int f = 0; f < F && cf + f < cover.mesh.num_faces(); ++f) {
      const int o = cover.offset[f];
      const int d = l + o;  // (l + o) mod N by one subtraction when o is in [0, N)
      out[cf + f] = o >= 0 && o < N && l < N ? (d >= N ? d - N : d) : d % N;
    }
  return out;
}

}  // namespace bcs
