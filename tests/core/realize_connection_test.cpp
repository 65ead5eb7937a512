#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/common/error.h"
#include "core/realize/cotan_laplacian.h"
#include "core/realize/laplacian_connection.h"
#include "core/realize/realized_field.h"
#include "tests/core/realize_test_support.h"

using namespace bcs;

namespace {

const std::vector<LayerTransform> kTurned{{}, {{0.3, 0, 0}, {90, 0, 30}, 1}, {{0, 0.5, 0}, {0, 20, 0}, 0.8}};

std::string message_of(const std::function<void()>& f) { return bcs_test::message_of<CoverError>(f); }

}  // namespace

TEST(RealizeConnection, HeldVerticesKeepTheirPlacesAndTheRestIsHarmonic) {
  const Scene s = bcs_test::realize_scene("torus", 1200, 3, {{10, 1}, {300, -1}});
  const VerifiedCover& c = s.cover();
  const LaplacianConnection lc(c.cover, c.safe.mesh, 0.4);
  const LayerPlacement p = layer_placement(c.safe.mesh, 3, kTurned);
  const std::vector<Vec3> placed = placed_positions(c.cover, c.safe.mesh, p);
  const Realization r = lc.realize(p);
  EXPECT_EQ(r.mode, RealizationMode::laplacian);
  int counts[3] = {0, 0, 0};
  const Eigen::SparseMatrix<double> K = cover_cotan_laplacian(c.cover, c.safe.mesh);
  Eigen::MatrixXd X(r.positions.size(), 3);
  for (size_t v = 0; v < r.positions.size(); ++v) X.row(static_cast<Eigen::Index>(v)) = r.positions[v].transpose();
  const Eigen::MatrixXd KX = K * X;
  double worst = 0;
  for (size_t v = 0; v < r.positions.size(); ++v) {
    ASSERT_TRUE(r.positions[v].allFinite()) << v;
    const ConnectionRole role = lc.roles()[v];
    ++counts[static_cast<int>(role)];
    if (role == ConnectionRole::smoothed)
      worst = std::max(worst, KX.row(static_cast<Eigen::Index>(v)).norm());
    else
      EXPECT_EQ(r.positions[v], placed[v]) << v;  // exactly, bit for bit
    // Held at its layer = farther than the threshold; stitched = on the essential cut graph.
    const double d = lc.cut_distance()[c.cover.base_vertex[v]];
    if (role == ConnectionRole::layer) EXPECT_GT(d, lc.threshold());
    if (role == ConnectionRole::stitched) EXPECT_EQ(d, 0);
    if (role == ConnectionRole::smoothed) EXPECT_TRUE(d > 0 && d <= lc.threshold());
  }
  EXPECT_GT(counts[0], 50);  // smoothed
  EXPECT_GT(counts[1], 50);  // held at a layer
  EXPECT_GT(counts[2], 5);   // stitched
  EXPECT_EQ(counts[0], lc.num_smoothed());
  EXPECT_LT(worst, 1e-10);  // (K x) = 0 on the smoothed vertices: harmonic
}

TEST(RealizeConnection, RealizedMeshHasTheCoversTopology) {
  for (int N : {2, 3, 4}) {
    const Scene s = bcs_test::realize_scene("torus", 1200, N, {{10, 1}, {300, -1}});
    const VerifiedCover& c = s.cover();
    const LaplacianConnection lc(c.cover, c.safe.mesh, 0.4);
    const std::vector<LayerTransform> t(kTurned.begin(), kTurned.begin() + std::min<int>(N, 3));
    SCOPED_TRACE("N = " + std::to_string(N));
    bcs_test::expect_cover_topology(c, lc.realize(layer_placement(c.safe.mesh, N, t)).positions);
    bcs_test::expect_cover_topology(c, lc.realize(layer_placement(c.safe.mesh, N, {}, 0.6)).positions);
  }
  // A ramification point of order 3 (index 1/3 on the sphere): three layers meet there.
  const Scene s = bcs_test::realize_scene("icosphere", 1280, 3, {{0, 1}, {5, 1}, {20, 1}, {40, 1}, {60, 1}, {100, 1}});
  const LaplacianConnection lc(s.cover().cover, s.cover().safe.mesh, 0.3);
  bcs_test::expect_cover_topology(s.cover(), lc.realize(layer_placement(s.cover().safe.mesh, 3, kTurned)).positions);
}

TEST(RealizeConnection, NewTransformsAreOnlyANewRightHandSide) {
  const Scene s = bcs_test::realize_scene("torus", 1200, 3, {{10, 1}, {300, -1}});
  const VerifiedCover& c = s.cover();
  LaplacianConnection stepped(c.cover, c.safe.mesh, 0.4, Factorise::in_steps);
  EXPECT_FALSE(stepped.ready());
  EXPECT_THROW(stepped.realize(layer_placement(c.safe.mesh, 3, {})), InternalError);
  // Each part of the set-up is a step of its own, then the factorisation's steps.
  std::vector<std::string> parts;
  do parts.push_back(stepped.prepare_step_name());
  while (!stepped.prepare(0.0));
  ASSERT_GT(parts.size(), 5u);
  EXPECT_EQ(std::vector<std::string>(parts.begin(), parts.begin() + 4),
            (std::vector<std::string>{"each vertex's layers", "distances to the essential cut graph", "the cover's Laplacian",
                                      "the free vertices' block"}));
  EXPECT_EQ(parts[4].rfind("factorising (", 0), 0u) << parts[4];
  // realize() is const: the factorisation made once serves every placement, and gives what
  // a connection built for that placement gives.
  const LaplacianConnection& once = stepped;
  for (const std::vector<LayerTransform>& t : {std::vector<LayerTransform>{}, kTurned}) {
    const LayerPlacement p = layer_placement(c.safe.mesh, 3, t, 2.0);
    EXPECT_EQ(once.realize(p).positions, laplacian_realization(c.cover, c.safe.mesh, p, 0.4).positions);
  }
  EXPECT_NE(once.realize(layer_placement(c.safe.mesh, 3, {})).positions, once.realize(layer_placement(c.safe.mesh, 3, kTurned)).positions);
}

TEST(RealizeConnection, ThresholdThatHoldsNothingIsRefused) {
  const Scene s = bcs_test::realize_scene("torus", 1200, 2, {{10, 1}, {300, -1}});
  const VerifiedCover& c = s.cover();
  const std::string msg = message_of([&] { LaplacianConnection(c.cover, c.safe.mesh, 50.0); });
  EXPECT_NE(msg.find("holds no vertex"), std::string::npos) << msg;
  EXPECT_NE(msg.find("smaller"), std::string::npos) << msg;
  EXPECT_THROW(LaplacianConnection(c.cover, c.safe.mesh, -0.1), CoverError);
  EXPECT_THROW(LaplacianConnection(c.cover, c.safe.mesh, std::nan("")), CoverError);
  // Threshold 0: every vertex off the cut is held, nothing is smoothed.
  EXPECT_EQ(LaplacianConnection(c.cover, c.safe.mesh, 0.0).num_smoothed(), 0);
}

TEST(RealizeConnection, WithoutStitchesTheRealizationIsThePlacement) {
  const Scene s = bcs_test::realize_scene("torus", 600, 3, {});
  const VerifiedCover& c = s.cover();
  const LaplacianConnection lc(c.cover, c.safe.mesh, 5.0);  // any threshold: nothing is near a cut
  EXPECT_EQ(lc.num_smoothed(), 0);
  const LayerPlacement p = layer_placement(c.safe.mesh, 3, kTurned);
  EXPECT_EQ(lc.realize(p).positions, placed_positions(c.cover, c.safe.mesh, p));
}

TEST(RealizeConnection, LiftedIndicesInPartsAreTheIndicesAtOnce) {
  const Scene s = bcs_test::realize_scene("torus", 1200, 3, {{10, 1}, {300, -1}});
  const VerifiedCover& c = s.cover();
  SurfaceMesh realized = c.cover.mesh;
  realized.positions() = laplacian_realization(c.cover, c.safe.mesh, layer_placement(c.safe.mesh, 3, kTurned, 2.0)).positions;
  SteppedLiftedIndices stepped(c.cover, c.safe.mesh, c.safe.field, realized);
  std::vector<std::string> parts;
  do parts.push_back(stepped.next_part());
  while (!stepped.step(0.0));
  EXPECT_EQ(parts, (std::vector<std::string>{"the frames", "the lifted field", "the transport", "the angle defects", "the matching"}));
  EXPECT_TRUE(stepped.step(0.0)) << "done stays done";
  EXPECT_EQ(stepped.indices(), realized_lifted_indices(c.cover, c.safe.mesh, c.safe.field, realized));
  bool ramified = false;  // the pair's lifts: (1 - 3) / 1 + 1 = -1 and (-1 - 3) / 1 + 1 = -3
  for (int v = 0; v < realized.num_vertices(); ++v) ramified = ramified || stepped.indices()[v] < 0;
  EXPECT_TRUE(ramified);
}
