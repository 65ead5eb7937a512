#include <gtest/gtest.h>

#include <numbers>
#include <algorithm>
#include <numeric>
#include <random>

#include "core/common/error.h"
#include "core/field/matching.h"
#include "core/field/prescribed_field.h"
#include "core/field/singularities.h"
#include "core/mesh/homology.h"
#include "core/mesh/primitives.h"

using namespace bcs;

namespace {

std::vector<Singularity> read_back(const PrescribedFieldSolver& solver, const SurfaceMesh& m, const RosyField& f) {
  const EdgeMatching mt = principal_matching(m, solver.transport(), f);
  return singularities(vertex_index_k(m, mt, solver.angle_defects()));
}

void expect_same(std::vector<Singularity> a, std::vector<Singularity> b) {
  auto key = [](const Singularity& s) { return s.vertex; };
  std::sort(a.begin(), a.end(), [&](auto& x, auto& y) { return key(x) < key(y); });
  std::sort(b.begin(), b.end(), [&](auto& x, auto& y) { return key(x) < key(y); });
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].vertex, b[i].vertex);
    EXPECT_EQ(a[i].k, b[i].k);
  }
}

}  // namespace

TEST(PrescribedField, SphereSingularitiesComeBackExactly) {
  const SurfaceMesh m = SurfaceMesh::from_soup(make_icosphere(1280));
  PrescribedFieldSolver solver(m, {});
  std::mt19937 rng(5);
  for (int N : {1, 2, 3, 4, 6}) {
    // N chi = 2N split into first-order singularities at random distinct vertices.
    std::vector<int> verts(m.num_vertices());
    std::iota(verts.begin(), verts.end(), 0);
    std::shuffle(verts.begin(), verts.end(), rng);
    std::vector<Singularity> req;
    for (int i = 0; i < 2 * N + 2; ++i) req.push_back({verts[i], 1});
    req.push_back({verts[2 * N + 2], -1});
    req.push_back({verts[2 * N + 3], -1});
    const PrescribedField pf = solver.solve(N, req);
    ASSERT_LT(pf.max_rotation_over_bound, 1.0) << "N=" << N;
    expect_same(read_back(solver, m, pf.field), req);
    // The designed rotations are exactly the principal rotations of the integrated field.
    const EdgeMatching mt = principal_matching(m, solver.transport(), pf.field);
    for (int e = 0; e < m.num_edges(); ++e) ASSERT_NEAR(mt.rotation[e], pf.rotation[e], 1e-9);
  }
}

TEST(PrescribedField, WrongSumSaysWhatToDo) {
  const SurfaceMesh m = SurfaceMesh::from_soup(make_icosphere(320));
  PrescribedFieldSolver solver(m, {});
  try {
    solver.solve(4, {{0, 1}, {1, 1}, {2, 1}});
    FAIL();
  } catch (const FieldError& e) {
    EXPECT_STREQ(e.what(), "indices sum to 3/4 but a sphere needs 2: add a singularity of index 5/4 or remove one of -5/4");
  }
  EXPECT_THROW(solver.solve(4, {{0, 4}, {0, 4}}), FieldError);
  EXPECT_THROW(solver.solve(4, {{-1, 8}}), FieldError);
  EXPECT_THROW(solver.solve(0, {}), FieldError);
}

TEST(PrescribedField, CheckRequestTorusMessage) {
  try {
    check_singularity_request(4, 100, 0, {{3, 1}, {4, 1}, {5, 1}});
    FAIL();
  } catch (const FieldError& e) {
    EXPECT_STREQ(e.what(), "indices sum to 3/4 but a torus needs 0: add a singularity of index -3/4 or remove one of +3/4");
  }
}

TEST(PrescribedField, WeightsAndTargetsGiveTheWeightedMinimiser) {
  // min sum w (delta - t)^2 under the constraints: the result meets them (same singularities
  // and holonomies as the plain solve) and no other field that meets them does better.
  const SurfaceMesh m = SurfaceMesh::from_soup(make_torus(400));
  const auto loops = homology_generators(m).dual_loops;
  const std::vector<Singularity> req = {{3, 1}, {90, -1}};
  PrescribedFieldSolver plain(m, loops);
  const PrescribedField p = plain.solve(4, req, {0, 1});
  std::vector<double> w(m.num_edges()), t(m.num_edges());
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(0.5, 4.0), v(-0.1, 0.1);
  for (int e = 0; e < m.num_edges(); ++e) w[e] = u(rng), t[e] = v(rng);
  PrescribedFieldSolver weighted(m, loops, Factorise::now, w);
  const PrescribedField q = weighted.solve(4, req, {0, 1}, t);
  expect_same(read_back(weighted, m, q.field), req);
  EXPECT_EQ(q.holonomy, p.holonomy);
  // Optimality: among fields with these constraints, perturbing q by the difference to p
  // (which also meets them) can only raise the weighted objective.
  auto objective = [&](const std::vector<double>& d) {
    double s = 0;
    for (int e = 0; e < m.num_edges(); ++e) s += w[e] * (d[e] - t[e]) * (d[e] - t[e]);
    return s;
  };
  for (double a : {-0.3, 0.2, 1.0}) {
    std::vector<double> mix(m.num_edges());
    for (int e = 0; e < m.num_edges(); ++e) mix[e] = q.rotation[e] + a * (p.rotation[e] - q.rotation[e]);
    EXPECT_GE(objective(mix), objective(q.rotation) - 1e-12);
  }
  plain.reweight(w);  // the same system as `weighted`, factorised again on the old ordering
  const PrescribedField r = plain.solve(4, req, {0, 1}, t);
  for (int e = 0; e < m.num_edges(); ++e) ASSERT_NEAR(r.rotation[e], q.rotation[e], 1e-12);
  const RosyField f = plain.integrate(4, q.rotation);  // the same spanning tree: the same angles
  for (int g = 0; g < m.num_faces(); ++g) ASSERT_NEAR(f.angle[g], q.field.angle[g], 1e-12);
}
