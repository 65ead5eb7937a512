// The full matrix: random fields on every closed mesh of tests/data (tests/core/test_meshes.h)
// x N in {1,2,3,4,5,6,8,20,100} (covers up to 1.1M triangles), each verified, read back from
// its OBJ + map files, with the Euler characteristic Riemann-Hurwitz gives; the covers up to
// 40k triangles run in the fast suite (tests/core/cover_mesh_files_test.cpp).
#include <gtest/gtest.h>

#include "core/mesh/repair/require_closed_manifold.h"
#include "tests/core/cover_test_support.h"
#include "tests/core/test_meshes.h"

using namespace bcs;

namespace {
class CoverOfDataMeshSlow : public ::testing::TestWithParam<bcs_test::TestMesh> {};
}  // namespace

TEST_P(CoverOfDataMeshSlow, RandomFieldsForEveryNAbove40kCoverTriangles) {
  const SurfaceMesh m = require_closed_manifold(read_mesh(GetParam().path()));
  int ran = 0;
  for (int N : {1, 2, 3, 4, 5, 6, 8, 20, 100}) {
    if (static_cast<long long>(N) * m.num_faces() <= 40000) continue;  // in the fast suite
    SCOPED_TRACE("N = " + std::to_string(N));
    ASSERT_NO_THROW(bcs_test::cover_round_trip(m, bcs_test::random_rosy_field(m.num_faces(), N, 7 * N + 1)));
    ++ran;
  }
  if (ran == 0) GTEST_SKIP() << "every cover of this mesh is small enough for the fast suite";
}

INSTANTIATE_TEST_SUITE_P(DataMeshes, CoverOfDataMeshSlow, ::testing::ValuesIn(bcs_test::closed_test_meshes()),
                         bcs_test::test_mesh_name);
