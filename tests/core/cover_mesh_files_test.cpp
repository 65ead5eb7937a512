// Random fields on every closed mesh of tests/data: each cover (up to 40k triangles here; the
// rest of N in {1..100} runs in tests/slow) passes every verification and reads back from its
// OBJ + map files.
#include <gtest/gtest.h>

#include <numeric>

#include "core/mesh/repair/require_closed_manifold.h"
#include "tests/core/cover_test_support.h"

using namespace bcs;

TEST(CoverMeshFiles, RandomFieldsOnEveryClosedTestMesh) {
  for (const char* name : {"genus0_tet.obj", "genus0_box_khronos.gltf", "genus1_bob_small.ply", "genus1_torus.obj",
                           "genus0_bunny.off", "genus2_eight.off", "genus3_3holes.off", "genus4_fertility.off",
                           "genus4_thingi_1146164.off"}) {
    const SurfaceMesh m = require_closed_manifold(read_mesh(std::string(BCS_TEST_DATA_DIR) + "/" + name));
    int ran = 0;
    for (int N : {1, 2, 3, 4, 5, 6, 8, 20, 100}) {
      if (static_cast<long long>(N) * m.num_faces() > 40000) continue;
      const RosyField field = bcs_test::random_rosy_field(m.num_faces(), N, 7 * N + 1);
      CoverReport r;
      ASSERT_NO_THROW(r = bcs_test::cover_round_trip(m, field)) << name << " N=" << N;
      EXPECT_TRUE(r.riemann_hurwitz_holds) << name << " N=" << N;
      ++ran;
    }
    EXPECT_GE(ran, 2) << name;
  }
}
