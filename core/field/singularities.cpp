#include "core/field/singularities.h"

#include <cmath>
#include <numbers>
#include <numeric>
#include <string>

#include "core/common/error.h"

namespace bcs {

std::vector<int> vertex_index_k(const SurfaceMesh& mesh, const EdgeMatching& matching,
                                const std::vector<double>& defects) {
  constexpr double kTwoPi = 2 * std::numbers::pi;
  const int N = matching.N;
  const double sector = kTwoPi / N;
  const int nv = mesh.num_vertices();
  // One pass over the halfedges: halfedge h contributes the crossing prev(h), from face(h)
  // to the next face counter-clockwise about tail(h) (no per-vertex fan lists).
  std::vector<double> raw(defects.begin(), defects.end());
  std::vector<long long> turns(nv, 0);
  std::vector<char> skip(nv, 1);  // unused or boundary vertices get k = 0
  for (int h = 0; h < mesh.num_halfedges(); ++h) skip[mesh.tail(h)] = 0;
  for (int h = 0; h < mesh.num_halfedges(); ++h) {
    const int v = mesh.tail(h), c = SurfaceMesh::prev(h);
    if (mesh.twin(c) < 0) {
      skip[v] = 2;
      continue;
    }
    const int e = mesh.edge(c);
    const bool canonical = mesh.edge_halfedge(e) == c;
    const int t = canonical ? matching.turns[e] : -matching.turns[e];
    turns[v] += t;
    raw[v] += (canonical ? matching.rotation[e] : -matching.rotation[e]) + sector * t;
  }
  std::vector<int> k(nv, 0);
  bool closed = true;
  long long total = 0;
  for (int v = 0; v < nv; ++v) {
    if (skip[v]) {
      closed = closed && skip[v] != 2;
      continue;
    }
    const double m = std::round(raw[v] / kTwoPi);
    if (std::abs(raw[v] - kTwoPi * m) > 1e-7)
      throw InternalError("index of vertex " + std::to_string(v) + " is not a multiple of 1/N (residual " +
                          std::to_string(raw[v] - kTwoPi * m) + " rad): transport or defects are inconsistent");
    k[v] = static_cast<int>(static_cast<long long>(N) * static_cast<long long>(m) - turns[v]);
    total += k[v];
  }
  if (closed && total != static_cast<long long>(N) * mesh.euler_characteristic())
    throw InternalError("Poincare-Hopf fails: indices sum to " + std::to_string(total) + "/" + std::to_string(N) +
                        " but N chi = " + std::to_string(N * mesh.euler_characteristic()));
  return k;
}

std::vector<Singularity> singularities(const std::vector<int>& k) {
  std::vector<Singularity> s;
  for (int v = 0; v < static_cast<int>(k.size()); ++v)
    if (k[v] != 0) s.push_back({v, k[v]});
  return s;
}

std::string index_string(int k, int N) {
  const int g = std::gcd(k, N);
  const int num = k / (g == 0 ? 1 : g), den = N / (g == 0 ? 1 : g);
  return den == 1 ? std::to_string(num) : std::to_string(num) + "/" + std::to_string(den);
}

}  // namespace bcs
