#include <gtest/gtest.h>

#include <set>

#include "core/animate/ramification_loop.h"
#include "core/common/error.h"
#include "tests/core/animate_test_support.h"

using namespace bcs;

namespace {

// A torus with a +- pair at N = 2 (two points of e = 2, one of them over a negative
// singularity) and a sphere with six +1/3 at N = 3 (six points of e = 3).
Scene torus_pair() { return bcs_test::realize_scene("torus", 1200, 2, {{10, 1}, {300, -1}}); }
Scene sphere_thirds() { return bcs_test::realize_scene("icosphere", 1280, 3, {{0, 1}, {5, 1}, {20, 1}, {40, 1}, {60, 1}, {100, 1}}); }

RamificationInflationParams at(int v) {
  RamificationInflationParams p;
  p.vertex = v;
  return p;
}

}  // namespace

// The lesson's claim, measured: once round p on the cover is e times round its base vertex,
// the same way round (a covering map keeps the orientation), for either sign of index.
TEST(RamificationLoop, ItsShadowWindsERoundTheBaseVertexThroughESheets) {
  for (const Scene& s : {torus_pair(), sphere_thirds()}) {
    const VerifiedCover& c = s.cover();
    for (int p : ramification_points(c.cover)) {
      SCOPED_TRACE("N = " + std::to_string(c.cover.N) + ", point " + std::to_string(p));
      const RamificationInflation inf(c.cover, c.safe.mesh, c.cover.mesh.positions(), at(p));
      const RamificationLoop loop = ramification_loop(c.cover, c.safe.mesh, inf);
      ASSERT_EQ(loop.face.size(), size_t(kLoopSamples));
      EXPECT_EQ(loop.vertex, p);
      EXPECT_EQ(loop.base_vertex, c.cover.base_vertex[p]);
      EXPECT_GT(loop.e, 1);
      EXPECT_NEAR(loop.turns, loop.e, 1e-9);
      EXPECT_DOUBLE_EQ(loop_turns_at(loop, 0), 0);
      EXPECT_DOUBLE_EQ(loop_turns_at(loop, 1), loop.turns);
      // Half way round in the chart is about half the turns (the chart is not conformal).
      EXPECT_NEAR(loop_turns_at(loop, 0.5), 0.5 * loop.e, 0.3);
      // Every sample lies in R, and the loop passes through at least e layers.
      std::set<int> layers;
      for (size_t i = 0; i < loop.face.size(); ++i) {
        EXPECT_NE(std::find(inf.region().face.begin(), inf.region().face.end(), loop.face[i]), inf.region().face.end());
        EXPECT_NEAR(loop.bary[i].sum(), 1, 1e-12);
        EXPECT_GE(loop.bary[i].minCoeff(), 0);
        layers.insert(c.cover.layer(loop.face[i]));
      }
      EXPECT_GE(static_cast<int>(layers.size()), loop.e);
      // On the cover the loop does not wind round p's base point e times: drawn colocated,
      // its points are the shadow's, but on the inflated cap it is one round circle (a circle
      // of latitude up to the faces' flatness): every point at about the same distance from
      // the hemisphere's axis and the same height along it.
      const std::vector<Vec3> x = loop_points(loop, c.cover.mesh, inf.positions(1));
      const SurfaceFrame& f = inf.frame();
      double lo = 1e300, hi = 0, h_lo = 1e300, h_hi = -1e300;
      for (const Vec3& q : x) {
        const Vec3 d = q - f.centre;
        const double h = d.dot(f.axis), r = (d - h * f.axis).norm();
        lo = std::min(lo, r), hi = std::max(hi, r), h_lo = std::min(h_lo, h), h_hi = std::max(h_hi, h);
      }
      // R has only a few rings of faces on these coarse meshes: its flat faces are chords of
      // the sphere, which bounds how round the loop can be.
      const double R = inf.hemisphere_radius();
      EXPECT_LT(hi - lo, 0.15 * R);
      EXPECT_LT(h_hi - h_lo, 0.15 * R);
      EXPECT_GT(lo, 0.3 * R);  // round the pole, not through it
      // Colocated (the rest pose), the cover points are the shadow's points.
      const std::vector<Vec3> rest = loop_points(loop, c.cover.mesh, c.cover.mesh.positions());
      const std::vector<Vec3> shadow = loop_shadow(loop, c.cover, c.safe.mesh);
      for (size_t i = 0; i < rest.size(); ++i) EXPECT_LT((rest[i] - shadow[i]).norm(), 1e-12);
    }
  }
}

TEST(RamificationLoop, RefusesARadiusOutsideTheChartAndTooFewSamples) {
  const Scene s = torus_pair();
  const VerifiedCover& c = s.cover();
  const RamificationInflation inf(c.cover, c.safe.mesh, c.cover.mesh.positions(), at(ramification_points(c.cover)[0]));
  EXPECT_THROW(ramification_loop(c.cover, c.safe.mesh, inf, 0), CoverError);
  EXPECT_THROW(ramification_loop(c.cover, c.safe.mesh, inf, 1), CoverError);
  EXPECT_THROW(ramification_loop(c.cover, c.safe.mesh, inf, 0.5, 4), CoverError);
}
