#include "core/field/matching.h"

#include <cmath>
#include <numbers>

namespace bcs {

namespace {
constexpr double kPi = std::numbers::pi;
}  // namespace

double wrap_pi_far(double a) {
  a = std::remainder(a, 2 * kPi);
  return a <= -kPi ? a + 2 * kPi : a;
}

int EdgeMatching::crossing_turns(const SurfaceMesh& m, int h) const {
  const int e = m.edge(h);
  return m.edge_halfedge(e) == h ? turns[e] : -turns[e];
}

double EdgeMatching::crossing_rotation(const SurfaceMesh& m, int h) const {
  const int e = m.edge(h);
  return m.edge_halfedge(e) == h ? rotation[e] : -rotation[e];
}

int EdgeMatching::crossing_gap(const SurfaceMesh& m, int h) const {
  const int e = m.edge(h);
  return m.edge_halfedge(e) == h ? gap[e] : (N - gap[e]) % N;
}

EdgeMatching principal_matching(const SurfaceMesh& mesh, const std::vector<double>& transport,
                                const RosyField& field) {
  const int N = field.N;
  EdgeMatching m;
  m.N = N;
  m.turns.assign(mesh.num_edges(), 0);
  m.rotation.assign(mesh.num_edges(), 0.0);
  m.gap.assign(mesh.num_edges(), 0);
  const double sector = 2 * kPi / N;
  for (int e = 0; e < mesh.num_edges(); ++e) {
    const int h = mesh.edge_halfedge(e);
    const int t = mesh.twin(h);
    if (t < 0) continue;
    const double d = wrap_pi(field.angle[SurfaceMesh::face_of(t)] - field.angle[SurfaceMesh::face_of(h)] - transport[e]);
    const int turns = static_cast<int>(std::round(d / sector));
    m.turns[e] = turns;
    m.rotation[e] = d - sector * turns;
    m.gap[e] = ((-turns) % N + N) % N;
  }
  return m;
}

double max_rotation_over_bound(const EdgeMatching& matching) {
  double mx = 0;
  for (double r : matching.rotation) mx = std::max(mx, std::abs(r));
  return mx / (kPi / matching.N);
}

bool is_representable(const EdgeMatching& matching) {
  double mx = 0;
  for (double r : matching.rotation) mx = std::max(mx, std::abs(r));
  return mx < kPi / matching.N - kRepresentabilityMargin;
}

}  // namespace bcs
