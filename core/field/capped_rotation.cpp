#include "core/field/capped_rotation.h"

#include <cmath>
#include <memory>
#include <numbers>

#include "core/field/matching.h"

namespace bcs {

namespace {

bool representable(const PrescribedField& f, int N) {
  const double bound = std::numbers::pi / N;
  return f.max_rotation_over_bound * bound < bound - kRepresentabilityMargin;
}

// The penalised objective along d + a (n - d): sum x^2 + mu sum max(0, |x| - cap)^2 is convex
// in a, so its minimiser on [0, 1] is where the derivative changes sign (bisection).
double line_search(const std::vector<double>& d, const std::vector<double>& n, double cap) {
  auto slope = [&](double a) {
    double g = 0;
    for (size_t e = 0; e < d.size(); ++e) {
      const double step = n[e] - d[e], x = d[e] + a * step;
      g += x * step;
      const double over = std::abs(x) - cap;
      if (over > 0) g += kCapPenalty * over * (x > 0 ? step : -step);
    }
    return g;
  };
  if (slope(1.0) <= 0) return 1.0;
  double lo = 0, hi = 1;
  for (int i = 0; i < 24; ++i) {  // to 6e-8 of the step
    const double mid = 0.5 * (lo + hi);
    (slope(mid) > 0 ? hi : lo) = mid;
  }
  return hi;
}

// Sum of the rotations along each generator loop: two iterates with the same sums satisfy the
// same constraints, so any blend of them does too.
std::vector<double> loop_sums(const SurfaceMesh& mesh, const std::vector<DualLoop>& loops, const std::vector<double>& d) {
  std::vector<double> out;
  for (const auto& loop : loops) {
    double s = 0;
    for (int c : loop.halfedges) s += mesh.edge_halfedge(mesh.edge(c)) == c ? d[mesh.edge(c)] : -d[mesh.edge(c)];
    out.push_back(s);
  }
  return out;
}

// `to` becomes from + a (to - from), its field integrated again from the blended rotations.
void blend(const PrescribedFieldSolver& solver, const PrescribedField& from, PrescribedField& to, double a, int N) {
  double energy = 0, mx = 0;
  for (size_t e = 0; e < to.rotation.size(); ++e) {
    const double d = to.rotation[e] = from.rotation[e] + a * (to.rotation[e] - from.rotation[e]);
    energy += d * d;
    mx = std::max(mx, std::abs(d));
  }
  to.energy = energy;
  to.max_rotation_over_bound = mx / (std::numbers::pi / N);
  to.field = solver.integrate(N, to.rotation);
}

}  // namespace

CappedRotationField capped_rotation_field(const SurfaceMesh& mesh, const std::vector<DualLoop>& generators, int N,
                                          const std::vector<Singularity>& singularities,
                                          const std::vector<std::optional<int>>& holonomy, PrescribedField start,
                                          double cap, const std::vector<signed char>& capped_hint, int max_iterations) {
  CappedRotationField out;
  out.field = std::move(start);
  const int ne = mesh.num_edges();
  std::vector<signed char>& active = out.capped;  // -1, 0, +1: held at -cap, free, held at +cap
  active.assign(ne, 0);
  std::unique_ptr<PrescribedFieldSolver> solver;  // factorised once, re-weighted after
  while (out.iterations < max_iterations && !representable(out.field, N)) {
    std::vector<signed char> next(ne, 0);
    bool changed = false;
    const bool hinted = out.iterations == 0 && static_cast<int>(capped_hint.size()) == ne;
    for (int e = 0; e < ne; ++e) {
      const double d = out.field.rotation[e];
      next[e] = hinted ? capped_hint[e] : std::abs(d) > cap ? (d > 0 ? 1 : -1) : 0;
      changed = changed || next[e] != active[e];
    }
    if (!changed) break;  // the quadratic model of this active set is exact: converged
    active = std::move(next);
    std::vector<double> weight(ne, 1.0), target(ne, 0.0);
    for (int e = 0; e < ne; ++e)
      if (active[e]) {  // w (d - t)^2 = d^2 + mu (d -+ cap)^2 + const
        weight[e] = 1 + kCapPenalty;
        target[e] = active[e] * cap * kCapPenalty / (1 + kCapPenalty);
      }
    if (solver)
      solver->reweight(weight);
    else
      solver = std::make_unique<PrescribedFieldSolver>(mesh, generators, Factorise::now, weight);
    PrescribedField step = solver->solve(N, singularities, holonomy, target);
    ++out.iterations;
    // Damped Newton: the model's minimiser can overshoot when the active set changes a lot.
    const auto a = loop_sums(mesh, generators, out.field.rotation), b = loop_sums(mesh, generators, step.rotation);
    bool same = true;
    for (size_t i = 0; i < a.size(); ++i) same = same && std::abs(a[i] - b[i]) < 1e-6;
    if (same) blend(*solver, out.field, step, line_search(out.field.rotation, step.rotation, cap), N);
    out.field = std::move(step);
  }
  for (double d : out.field.rotation) out.excess += std::max(0.0, std::abs(d) - cap);
  return out;
}

}  // namespace bcs
