#include "core/cover/branched_cover.h"

#include <numeric>
#include <string>

#include "core/common/error.h"

namespace bcs {

namespace {

// Components of the cover from the base's dual graph and the layer gaps alone: along a dual
// spanning tree layer l of f is joined to layer l + phi_g - phi_f of g; every other edge
// closes a loop whose total shift z joins layers z apart, so a base component whose loops
// have shifts generating d Z_N carries d cover components, (l - phi_f) mod d.
void label_components(const SurfaceMesh& base, const CutGraph& cut, BranchedCover& cover) {
  const int nf = base.num_faces(), N = cut.N;
  std::vector<int> phi(nf, -1), base_comp(nf, -1), order;
  order.reserve(nf);
  std::vector<int> modulus, first;
  int total = 0;
  for (int s = 0; s < nf; ++s) {
    if (base_comp[s] >= 0) continue;
    const int c = static_cast<int>(modulus.size());
    int d = N;
    phi[s] = 0;
    base_comp[s] = c;
    const size_t begin = order.size();
    order.push_back(s);
    for (size_t q = begin; q < order.size(); ++q) {
      const int f = order[q];
      for (int i = 0; i < 3; ++i) {
        const int h = SurfaceMesh::halfedge(f, i);
        const int g = SurfaceMesh::face_of(base.twin(h));
        const int shifted = (phi[f] + cut.crossing_layer_gap(base, h)) % N;
        if (base_comp[g] < 0) {
          base_comp[g] = c;
          phi[g] = shifted;
          order.push_back(g);
        } else {
          d = std::gcd(d, ((shifted - phi[g]) % N + N) % N);
        }
      }
    }
    modulus.push_back(d);
    first.push_back(total);
    total += d;
  }
  cover.num_components = total;
  cover.component.resize(static_cast<size_t>(N) * nf);
  for (int l = 0; l < N; ++l)
    for (int f = 0; f < nf; ++f) {
      const int c = base_comp[f];
      cover.component[static_cast<size_t>(l) * nf + f] = first[c] + ((l - phi[f]) % N + N) % N % modulus[c];
    }
}

}  // namespace

BranchedCover build_cover(const SurfaceMesh& base, const CutGraph& cut, const std::vector<int>& k) {
  const int N = cut.N, nf = base.num_faces(), nv = base.num_vertices(), nh = base.num_halfedges();
  if (static_cast<int>(cut.offset.size()) != nf || static_cast<int>(cut.layer_gap.size()) != base.num_edges() ||
      static_cast<int>(k.size()) != nv)
    throw InternalError("build_cover: the cut graph or the indices do not belong to this mesh");
  if (static_cast<long long>(N) * nh >= (1LL << 31))
    throw CoverError("a " + std::to_string(N) + "-fold cover of " + std::to_string(nf) +
                     " faces has more halfedges than 32-bit ids can count: lower N or use a coarser mesh");

  // Per base halfedge: its layer gap, and the layer shift accumulated walking the fan of its
  // tail from vertex_halfedge(tail) (reduced mod the vertex's sheet count below).
  std::vector<int> gap(nh), shift(nh, -1);
  for (int h = 0; h < nh; ++h) gap[h] = cut.crossing_layer_gap(base, h);
  std::vector<int> sheets(nv, 0), first(nv + 1, 0);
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
    sheets[v] = std::gcd(s, N);
    first[v + 1] = first[v] + sheets[v];
  }
  for (int h = 0; h < nh; ++h)
    if (shift[h] < 0)
      throw CoverError("base vertex " + std::to_string(base.tail(h)) +
                       " has more than one fan of faces (a pinch vertex): the base must be a manifold");
  const int ncv = first[nv];

  const long long ncf = static_cast<long long>(N) * nf;
  std::vector<std::array<int, 3>> tris(ncf);
  std::vector<int> twin(3 * ncf);
  // sheet[h] = ((l - shift[h]) mod N) mod sheets[tail(h)] for the current layer l, stepped
  // by one per layer (cheaper than two divisions per corner).
  std::vector<int> sheet(nh);
  for (int h = 0; h < nh; ++h) {
    const int d = sheets[base.tail(h)];
    sheet[h] = (d - shift[h] % d) % d;
  }
  const auto& btris = base.triangles();
  const auto& btwin = base.twins();
  for (int l = 0; l < N; ++l) {
    std::array<int, 3>* tl = tris.data() + static_cast<size_t>(l) * nf;
    int* wl = twin.data() + static_cast<size_t>(l) * nh;
    for (int f = 0; f < nf; ++f) {
      for (int i = 0; i < 3; ++i) {
        const int h = 3 * f + i;
        const int v = btris[f][i];
        tl[f][i] = first[v] + sheet[h];
        if (++sheet[h] == sheets[v]) sheet[h] = 0;
        int m = l + gap[h];
        if (m >= N) m -= N;
        wl[h] = m * nh + btwin[h];
      }
    }
  }
  std::vector<Vec3> positions(ncv);
  BranchedCover cover;
  cover.base_vertex.resize(ncv);
  for (int v = 0; v < nv; ++v)
    for (int p = first[v]; p < first[v + 1]; ++p) {
      positions[p] = base.position(v);
      cover.base_vertex[p] = v;
    }
  cover.N = N;
  cover.base_faces = nf;
  cover.mesh = SurfaceMesh::from_gluing(std::move(positions), std::move(tris), std::move(twin));
  cover.base_face.resize(ncf);
  cover.direction.resize(ncf);
  for (int l = 0; l < N; ++l)
    for (int f = 0; f < nf; ++f) {
      const size_t cf = static_cast<size_t>(l) * nf + f;
      cover.base_face[cf] = f;
      int d = l + cut.offset[f];
      cover.direction[cf] = d >= N ? d - N : d;
    }
  for (int v = 0; v < nv; ++v) {
    if (k[v] == 0) continue;
    Ramification r;
    r.base_vertex = v;
    r.k = k[v];
    r.preimages = sheets[v];
    r.e = N / sheets[v];
    for (int p = first[v]; p < first[v + 1]; ++p) r.cover_vertices.push_back(p);
    cover.ramification.push_back(std::move(r));
  }
  label_components(base, cut, cover);
  return cover;
}

std::vector<int> cover_vertex_ranges(const BranchedCover& cover) {
  int nv = 0;
  for (int v : cover.base_vertex) nv = std::max(nv, v + 1);
  std::vector<int> first(nv + 1, 0);
  for (int v : cover.base_vertex) ++first[v + 1];
  for (int v = 0; v < nv; ++v) first[v + 1] += first[v];
  return first;
}

}  // namespace bcs
