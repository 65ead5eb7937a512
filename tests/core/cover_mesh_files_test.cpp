// Random fields on every closed mesh of tests/data (tests/core/test_meshes.h): each cover (up
// to 40k triangles here; the rest of N in {1..100} runs in tests/slow) passes every
// verification, reads back from its OBJ + map files, and has the Euler characteristic
// Riemann-Hurwitz gives (cover_round_trip checks both).
#include <gtest/gtest.h>

#include "core/mesh/repair/require_closed_manifold.h"
#include "tests/core/cover_test_support.h"
#include "tests/core/test_meshes.h"

using namespace bcs;

namespace {
class CoverOfDataMesh : public ::testing::TestWithParam<bcs_test::TestMesh> {};
}  // namespace

TEST_P(CoverOfDataMesh, RandomFieldsForEveryNUpTo40kCoverTriangles) {
  const SurfaceMesh m = require_closed_manifold(read_mesh(GetParam().path()));
  int ran = 0;
  for (int N : {1, 2, 3, 4, 5, 6, 8, 20, 100}) {
    if (static_cast<long long>(N) * m.num_faces() > 40000) continue;
    SCOPED_TRACE("N = " + std::to_string(N));
    const RosyField field = bcs_test::random_rosy_field(m.num_faces(), N, 7 * N + 1);
    ASSERT_NO_THROW(bcs_test::cover_round_trip(m, field));
    ++ran;
  }
  EXPECT_GE(ran, 2);
}

INSTANTIATE_TEST_SUITE_P(DataMeshes, CoverOfDataMesh, ::testing::ValuesIn(bcs_test::closed_test_meshes()),
                         bcs_test::test_mesh_name);
