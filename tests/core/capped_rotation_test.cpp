#include <gtest/gtest.h>

#include <numbers>

#include "core/field/capped_rotation.h"
#include "core/field/field_analysis.h"
#include "core/mesh/homology.h"
#include "core/mesh/io/mesh_io.h"
#include "core/mesh/repair/require_closed_manifold.h"

using namespace bcs;

namespace {

// bob's plain field at N and the capped one, the plain field's holonomies kept.
struct Bob {
  SurfaceMesh mesh = require_closed_manifold(read_mesh(std::string(BCS_TEST_DATA_DIR) + "/genus1_bob_small.ply"));
  std::vector<DualLoop> loops = homology_generators(mesh).dual_loops;
  PrescribedFieldSolver solver{mesh, loops};
  PrescribedField plain;
  std::vector<std::optional<int>> hol;
  CappedRotationField capped;
  Bob(int N, double cap) {
    plain = solver.solve(N, {});
    hol.assign(plain.holonomy.begin(), plain.holonomy.end());
    capped = capped_rotation_field(mesh, loops, N, {}, hol, plain, cap);
  }
};

}  // namespace

TEST(CappedRotation, SpreadsTheRotationBelowTheCapWithTheSameSingularities) {
  // bob at N = 7: the minimal-norm field turns by 1.47 pi/N next to its sharpest vertex,
  // whose valence allows less; the capped one is representable after a few solves (it stops
  // there), reads back the same (no) singularities and holonomies, and is less smooth.
  const int N = 7;
  const Bob b(N, 0.9 * std::numbers::pi / N);
  const CappedRotationField& c = b.capped;
  ASSERT_GT(b.plain.max_rotation_over_bound, 1.0);
  EXPECT_GT(c.iterations, 0);
  EXPECT_LT(c.field.max_rotation_over_bound, 1.0);
  EXPECT_GE(c.field.energy, b.plain.energy);
  const FieldAnalysis a = analyze_field(b.mesh, c.field.field, b.loops);
  EXPECT_TRUE(a.representable);
  EXPECT_TRUE(a.singularities.empty());
  for (size_t i = 0; i < b.hol.size(); ++i) EXPECT_EQ(a.holonomy[i], *b.hol[i]);
  EXPECT_EQ(c.capped.size(), static_cast<size_t>(b.mesh.num_edges()));
}

TEST(CappedRotation, WithoutRoomTheExcessSitsOnTheSharpVertex) {
  // At N = 64 bob's sharpest vertex (defect 2.9 rad, valence 7) needs N K / pi = 59 edges'
  // worth of pi/N: no field fits, and the excess left after capping is on its edges.
  const int N = 64;
  const double cap = 0.9 * std::numbers::pi / N;
  const Bob b(N, cap);
  const SurfaceMesh& m = b.mesh;
  const CappedRotationField& c = b.capped;
  EXPECT_GT(c.field.max_rotation_over_bound, 1.0);
  const std::vector<double>& K = b.solver.angle_defects();
  int sharp = 0;
  for (int v = 1; v < m.num_vertices(); ++v)
    if (K[v] > K[sharp]) sharp = v;
  double at_sharp = 0;
  for (int h : m.outgoing_halfedges(sharp)) at_sharp += std::max(0.0, std::abs(c.field.rotation[m.edge(h)]) - cap);
  EXPECT_GT(at_sharp, 0.5 * (N * K[sharp] / std::numbers::pi - m.outgoing_halfedges(sharp).size()) * cap);
  EXPECT_GT(c.excess, at_sharp - 1e-12);
}
