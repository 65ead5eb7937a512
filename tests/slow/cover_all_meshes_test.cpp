// The full matrix: random fields on every closed mesh of tests/data x N in {1,2,3,4,5,6,8,20,100}
// (covers up to 1.1M triangles), each verified and read back from its OBJ + map files.
#include <gtest/gtest.h>

#include "core/mesh/repair/require_closed_manifold.h"
#include "tests/core/cover_test_support.h"

using namespace bcs;

TEST(CoverAllMeshesSlow, RandomFieldsEveryMeshEveryN) {
  for (const char* name : {"genus0_tet.obj", "genus0_box_khronos.gltf", "genus1_bob_small.ply", "genus1_torus.obj",
                           "genus0_bunny.off", "genus2_eight.off", "genus3_3holes.off", "genus4_fertility.off",
                           "genus4_thingi_1146164.off"}) {
    const SurfaceMesh m = require_closed_manifold(read_mesh(std::string(BCS_TEST_DATA_DIR) + "/" + name));
    for (int N : {1, 2, 3, 4, 5, 6, 8, 20, 100}) {
      if (static_cast<long long>(N) * m.num_faces() <= 40000) continue;  // in the fast suite
      CoverReport r;
      ASSERT_NO_THROW(r = bcs_test::cover_round_trip(m, bcs_test::random_rosy_field(m.num_faces(), N, 7 * N + 1)))
          << name << " N=" << N;
      EXPECT_TRUE(r.riemann_hurwitz_holds) << name << " N=" << N;
    }
  }
}
