// The cover check (core/cover/verify_cover.h) on realizations: positions that are not the
// base's. Its lifted half pushes the field forward through each face's affine map
// (core/cover/lifted_field.h), so it passes, lifted indices included, on placed, turned and
// smoothed layers, with the index at every lift measured, not assumed.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <numeric>

#include "core/cover/lifted_field.h"
#include "core/realize/laplacian_connection.h"
#include "core/realize/layer_placement.h"
#include "tests/core/realize_test_support.h"

using namespace bcs;

namespace {

const std::vector<LayerTransform> kTurned{{}, {{0.3, 0, 0}, {90, 0, 30}, 1}, {{0, 0.5, 0}, {0, 20, 0}, 0.8}};

// Every ramification point's measured lifted indices are (k - N)/gcd(k, N) + 1, computed here.
void expect_lifted_indices_measured(const CoverReport& r, int N) {
  ASSERT_FALSE(r.ramification.empty());
  for (const RamificationCheck& c : r.ramification) {
    ASSERT_EQ(c.lifted_index.size(), c.cover_vertices.size()) << "vertex " << c.base_vertex;
    const int want = (c.k - N) / std::gcd(c.k, N) + 1;
    for (int index : c.lifted_index) EXPECT_EQ(index, want) << "over base vertex " << c.base_vertex;
  }
}

}  // namespace

TEST(LiftedField, PushForwardTurnsWithATurnedTriangleAndShearsWithAStretchedOne) {
  const std::array<Vec3, 3> from{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
  // Turned by 90 degrees about z and lifted: x -> y, y -> -x.
  const std::array<Vec3, 3> turned{Vec3(0, 0, 2), Vec3(0, 1, 2), Vec3(-1, 0, 2)};
  EXPECT_LT((push_forward(from, turned, Vec3(1, 0, 0)) - Vec3(0, 1, 0)).norm(), 1e-15);
  EXPECT_LT((push_forward(from, turned, Vec3(0.5, 0.5, 0)) - Vec3(-0.5, 0.5, 0)).norm(), 1e-15);
  // Stretched along x by 3 and stood up in the xz plane: (x, y) -> (3x, 0, y).
  const std::array<Vec3, 3> stretched{Vec3(0, 0, 0), Vec3(3, 0, 0), Vec3(0, 0, 1)};
  EXPECT_LT((push_forward(from, stretched, Vec3(1, 1, 0)) - Vec3(3, 0, 1)).norm(), 1e-15);
}

TEST(RealizeCheckCover, LaplacianRealizationPassesTheWholeCheck) {
  for (int N : {2, 3, 4}) {
    SCOPED_TRACE("N = " + std::to_string(N));
    const Scene s = bcs_test::realize_scene("torus", 1200, N, {{10, 1}, {300, -1}});
    const VerifiedCover& c = s.cover();
    const LaplacianConnection lc(c.cover, c.safe.mesh, 0.4);
    const std::vector<LayerTransform> t(kTurned.begin(), kTurned.begin() + std::min<int>(N, 3));
    const CoverReport r = bcs_test::check_realized(c, lc.realize(layer_placement(c.safe.mesh, N, t)).positions);
    EXPECT_TRUE(r.ok()) << (r.failures.empty() ? "" : r.failures.front());
    EXPECT_TRUE(r.lifted_indices);
    expect_lifted_indices_measured(r, N);
  }
}

TEST(RealizeCheckCover, StackedCoverWithTurnedLayersPassesTheWholeCheck) {
  // Index 1/3 at six vertices of the sphere: ramification points where three layers meet.
  const Scene s = bcs_test::realize_scene("icosphere", 1280, 3, {{0, 1}, {5, 1}, {20, 1}, {40, 1}, {60, 1}, {100, 1}});
  const VerifiedCover& c = s.cover();
  const std::vector<Vec3> stacked = placed_positions(c.cover, c.safe.mesh, layer_placement(c.safe.mesh, 3, kTurned));
  const CoverReport r = bcs_test::check_realized(c, stacked);
  EXPECT_TRUE(r.ok()) << (r.failures.empty() ? "" : r.failures.front());
  EXPECT_TRUE(r.lifted_indices);
  expect_lifted_indices_measured(r, 3);
  // The turned layer really is turned: its faces' normals are not the base faces' normals.
  int turned_faces = 0;
  SurfaceMesh realized = c.cover.mesh;
  realized.positions() = stacked;
  const FaceFrames base_frames = face_frames(c.safe.mesh), frames = face_frames(realized);
  for (int cf = 0; cf < realized.num_faces(); ++cf)
    if (c.cover.layer(cf) == 1) turned_faces += frames.normal[cf].dot(base_frames.normal[c.cover.base_face(cf)]) < 0.5;
  EXPECT_GT(turned_faces, c.safe.mesh.num_faces() / 4);
}
