#include <gtest/gtest.h>

#include <numbers>
#include <algorithm>
#include <numeric>
#include <random>

#include "core/common/error.h"
#include "core/field/matching.h"
#include "core/field/prescribed_field.h"
#include "core/field/singularities.h"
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
