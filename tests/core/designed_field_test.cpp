#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

#include "core/common/error.h"
#include "core/field/designed_field.h"
#include "core/field/holonomy.h"
#include "core/field/matching.h"
#include "core/field/transport.h"
#include "core/mesh/geometry.h"
#include "core/mesh/homology.h"
#include "core/mesh/primitives.h"

using namespace bcs;

namespace {

struct FieldSetup {
  SurfaceMesh mesh;
  std::vector<DualLoop> loops;
  std::unique_ptr<PrescribedFieldSolver> solver;
  explicit FieldSetup(const TriangleSoup& soup) : mesh(SurfaceMesh::from_soup(soup)) {
    loops = homology_generators(mesh).dual_loops;
    solver = std::make_unique<PrescribedFieldSolver>(mesh, loops);
  }
};

// Re-measure everything from the written field alone (fresh frames, transport, matching).
void expect_reads_back(const DesignedField& d, const std::vector<Singularity>& req) {
  const FaceFrames fr = face_frames(d.mesh);
  const EdgeMatching mt = principal_matching(d.mesh, edge_transport(d.mesh, fr), d.field);
  ASSERT_TRUE(is_representable(mt)) << max_rotation_over_bound(mt);
  const auto k = vertex_index_k(d.mesh, mt, angle_defects(d.mesh));
  std::vector<int> want(d.mesh.num_vertices(), 0);
  for (const auto& s : req) want[s.vertex] = s.k;
  EXPECT_EQ(k, want);
  EXPECT_EQ(generator_holonomies(d.mesh, mt, d.generators), d.analysis.holonomy);
}

}  // namespace

TEST(DesignedField, TorusPairWithPrescribedHolonomies) {
  FieldSetup s(make_torus(1200));
  ASSERT_EQ(s.loops.size(), 2u);
  for (int N : {2, 3, 4}) {
    const std::vector<Singularity> req = {{10, 1}, {300, -1}};
    for (int h0 = 0; h0 < N; ++h0) {
      const DesignedField d = design_field(s.mesh, s.loops, *s.solver, N, req, {h0, (h0 + 1) % N});
      expect_reads_back(d, req);
      EXPECT_EQ(d.analysis.holonomy[0], h0);
      EXPECT_EQ(d.analysis.holonomy[1], (h0 + 1) % N);
    }
  }
}

TEST(DesignedField, HigherOrderNeedsRefinementAndGetsIt) {
  FieldSetup s(make_icosphere(1280));
  const std::vector<Singularity> req = {{0, 2}, {100, 2}, {200, 3}, {300, -1}};  // N = 3, sum 6
  EXPECT_THROW(design_field(s.mesh, s.loops, *s.solver, 3, req, {}, {.allow_refine = false}), FieldError);
  const DesignedField d = design_field(s.mesh, s.loops, *s.solver, 3, req, {});
  EXPECT_GT(d.faces_added, 0);
  expect_reads_back(d, req);
  // Original vertices keep their ids and positions.
  for (int v = 0; v < s.mesh.num_vertices(); ++v) ASSERT_EQ(d.mesh.position(v), s.mesh.position(v));
}

TEST(DesignedField, LargeNOnTheTorusRefinesUntilRepresentable) {
  FieldSetup s(make_torus(1152));
  const std::vector<Singularity> req = {{5, 1}, {200, -1}, {400, 1}, {500, -1}};
  const DesignedField d = design_field(s.mesh, s.loops, *s.solver, 100, req, {});
  expect_reads_back(d, req);
  EXPECT_LT(d.analysis.max_rotation_over_bound, 1.0);
}

TEST(DesignedField, RandomSetsOnATorusUpToN20) {
  FieldSetup s(make_torus(800));
  std::mt19937 rng(11);
  for (int N : {1, 2, 5, 8, 20}) {
    std::vector<int> verts(s.mesh.num_vertices());
    std::iota(verts.begin(), verts.end(), 0);
    std::shuffle(verts.begin(), verts.end(), rng);
    std::vector<Singularity> req;
    int sum = 0;
    for (int i = 0; i < 5; ++i) {
      const int k = static_cast<int>(rng() % 5) - 2;
      if (k == 0) continue;
      req.push_back({verts[i], k});
      sum += k;
    }
    if (sum != 0) req.push_back({verts[10], -sum});
    const DesignedField d = design_field(s.mesh, s.loops, *s.solver, N, req, {});
    expect_reads_back(d, req);
  }
}
