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
  std::vector<int> k(mesh.num_vertices(), 0);
  bool closed = true;
  long long total = 0;
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    if (mesh.vertex_halfedge(v) < 0) continue;
    if (mesh.is_boundary_vertex(v)) {
      closed = false;
      continue;
    }
    double raw = defects[v];
    long long turns = 0;
    for (int h : mesh.outgoing_halfedges(v)) {
      const int crossing = SurfaceMesh::prev(h);  // from face(h) to the next face counter-clockwise
      const int t = matching.crossing_turns(mesh, crossing);
      turns += t;
      raw += matching.crossing_rotation(mesh, crossing) + sector * t;
    }
    const double m = std::round(raw / kTwoPi);
    if (std::abs(raw - kTwoPi * m) > 1e-7)
      throw InternalError("index of vertex " + std::to_string(v) + " is not a multiple of 1/N (residual " +
                          std::to_string(raw - kTwoPi * m) + " rad): transport or defects are inconsistent");
    k[v] = static_cast<int>(static_cast<long long>(N) * static_cast<long long>(m) - turns);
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
