// The paper's own scale cases (section 9), with prescribed fields (refined where the field
// would turn too fast), made safe, built and verified: the handle counts must come out.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

#include "core/cover/verified_cover.h"
#include "core/cover/verify_cover.h"
#include "core/field/designed_field.h"
#include "core/field/singularities.h"
#include "core/field/transport.h"
#include "core/mesh/geometry.h"
#include "core/mesh/io/mesh_io.h"
#include "core/mesh/primitives.h"
#include "core/mesh/repair/require_closed_manifold.h"

using namespace bcs;

namespace {

// Index numerators of a field as principal matching reads it.
std::vector<int> indices_of(const SurfaceMesh& m, const RosyField& f) {
  return vertex_index_k(m, principal_matching(m, edge_transport(m, face_frames(m)), f), angle_defects(m));
}

CoverReport paper_case(const SurfaceMesh& m, int N, int positive, int negative, unsigned seed) {
  const auto gens = homology_generators(m).dual_loops;
  PrescribedFieldSolver solver(m, gens);
  std::vector<int> verts(m.num_vertices());
  std::iota(verts.begin(), verts.end(), 0);
  std::shuffle(verts.begin(), verts.end(), std::mt19937(seed));
  std::vector<Singularity> req;
  for (int i = 0; i < positive + negative; ++i) req.push_back({verts[i], i < positive ? 1 : -1});
  const DesignedField d = design_field(m, gens, solver, N, req, {});
  const VerifiedCover built = build_verified_cover(d.mesh, d.field, indices_of(d.mesh, d.field));
  const SafeBase& safe = built.safe;
  const CoverReport& r = built.report;
  int singular = 0;
  for (int k : safe.k) singular += k != 0;
  EXPECT_EQ(singular, positive + negative);
  std::printf("N=%d, %d singularities: base %d faces (%d added), cover %d faces, %d handles\n", N, singular,
              safe.mesh.num_faces(), d.faces_added + safe.faces_added, r.faces, r.handles);
  return r;
}

}  // namespace

TEST(CoverPaperScaleSlow, TorusTwoRosy704SingularitiesGives353Handles) {
  const SurfaceMesh m = SurfaceMesh::from_soup(make_torus(8000));
  const CoverReport r = paper_case(m, 2, 352, 352, 1);
  EXPECT_EQ(r.components, 1);
  EXPECT_EQ(r.handles, 353);
  EXPECT_EQ(r.handles_formula, 353);
}

TEST(CoverPaperScaleSlow, GenusSixTwentyRosy958SingularitiesGives9202Handles) {
  const SurfaceMesh m = SurfaceMesh::from_soup(make_genus_surface(6, 12000));
  ASSERT_EQ(m.euler_characteristic(), -10);
  const CoverReport r = paper_case(m, 20, 379, 579, 2);
  EXPECT_EQ(r.components, 1);
  EXPECT_EQ(r.handles, 9202);
  EXPECT_EQ(r.handles_formula, 9202);
}

TEST(CoverPaperScaleSlow, DoubleTorusHundredRosy426SingularitiesGives21188Handles) {
  const SurfaceMesh m = require_closed_manifold(read_mesh(std::string(BCS_TEST_DATA_DIR) + "/genus2_eight.off"));
  const CoverReport r = paper_case(m, 100, 113, 313, 2024);
  EXPECT_EQ(r.components, 1);
  EXPECT_EQ(r.handles, 21188);
  EXPECT_EQ(r.handles_formula, 21188);
}
