// The full matrix: random fields on every closed mesh of tests/data (tests/core/test_meshes.h)
// x N in {1,2,3,4,5,6,8,20,100} (covers up to 1.1M triangles), each verified, read back from
// its OBJ + map files, with the Euler characteristic Riemann-Hurwitz gives; the covers up to
// 40k triangles run in the fast suite (tests/core/cover_mesh_files_test.cpp).
#include <gtest/gtest.h>

#include <vector>

#include "core/mesh/repair/require_closed_manifold.h"
#include "tests/core/cover_test_support.h"
#include "tests/core/test_meshes.h"

using namespace bcs;

namespace {

constexpr int kNs[] = {1, 2, 3, 4, 5, 6, 8, 20, 100};
constexpr long long kFastSuiteCoverFaces = 40000;  // covers up to this many faces run in the fast suite

class CoverOfDataMeshSlow : public ::testing::TestWithParam<bcs_test::TestMesh> {};

// The closed meshes with a cover too large for the fast suite (at N = 100 at least).
std::vector<bcs_test::TestMesh> meshes_with_large_covers() {
  std::vector<bcs_test::TestMesh> out;
  for (const bcs_test::TestMesh& m : bcs_test::closed_test_meshes())
    if (100LL * m.F > kFastSuiteCoverFaces) out.push_back(m);
  return out;
}

}  // namespace

TEST_P(CoverOfDataMeshSlow, RandomFieldsForEveryNAbove40kCoverTriangles) {
  const SurfaceMesh m = require_closed_manifold(read_mesh(GetParam().path()));
  int ran = 0;
  for (int N : kNs) {
    if (static_cast<long long>(N) * m.num_faces() <= kFastSuiteCoverFaces) continue;
    SCOPED_TRACE("N = " + std::to_string(N));
    ASSERT_NO_THROW(bcs_test::cover_round_trip(m, bcs_test::random_rosy_field(m.num_faces(), N, 7 * N + 1)));
    ++ran;
  }
  EXPECT_GE(ran, 1);
}

INSTANTIATE_TEST_SUITE_P(DataMeshes, CoverOfDataMeshSlow, ::testing::ValuesIn(meshes_with_large_covers()),
                         bcs_test::test_mesh_name);
