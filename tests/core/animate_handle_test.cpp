#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <set>

#include "core/animate/handle_inflation.h"
#include "core/animate/handle_loops.h"
#include "core/animate/ramification_inflation.h"
#include "core/common/number_text.h"
#include "core/mesh/homology.h"
#include "core/realize/edge_distances.h"
#include "core/realize/laplacian_connection.h"
#include "core/realize/self_intersections.h"
#include "tests/core/animate_test_support.h"
#include "tests/core/homology_checks.h"

using namespace bcs;

namespace {

Scene torus_pair() { return bcs_test::realize_scene("torus", 1200, 2, {{10, 1}, {300, -1}}); }
// e = 4 at both points: loops through them made faces nearly edge-on (worst cosine 0.03).
Scene torus_pair_n4() { return bcs_test::realize_scene("torus", 2000, 4, {{10, 1}, {500, -1}}); }
Scene sphere_thirds() { return bcs_test::realize_scene("icosphere", 1280, 3, {{0, 1}, {5, 1}, {20, 1}, {40, 1}, {60, 1}, {100, 1}}); }

// Pairs of band faces that cross (the band on its own).
long long band_crossings(const std::vector<Vec3>& x, const HandleInflation& h) {
  std::vector<Vec3> on_band(h.band().vertex.size());
  for (size_t i = 0; i < on_band.size(); ++i) on_band[i] = x[h.band().vertex[i]];
  return count_self_intersections(on_band, h.band().mesh.triangles());
}

// The morph's contract, and at t = 1 the band on the half torus.
void expect_inflation_contract(const VerifiedCover& c, const HandleInflation& h) {
  bcs_test::expect_morph_contract(c, h);
  const std::vector<Vec3> x = h.positions(1);
  double worst = 0;
  for (int v : h.band().vertex) worst = std::max(worst, half_torus_distance(h.frame(), h.major_radius(), h.minor_radius(), x[v]));
  EXPECT_LT(worst, 1e-12 * h.major_radius());
}

// Each handle loop of both scenes, inflated with the automatic values.
void for_default_handles(const std::function<void(const VerifiedCover&, const HandleInflation&)>& check) {
  for (const Scene& s : {torus_pair(), sphere_thirds(), torus_pair_n4()}) {
    const VerifiedCover& c = s.cover();
    const std::vector<std::vector<int>> loops = cover_handle_loops(c.cover, c.safe.mesh);
    for (int i = 0; i < static_cast<int>(loops.size()); ++i) {
      SCOPED_TRACE("N = " + std::to_string(c.cover.N) + ", loop " + std::to_string(i));
      HandleInflationParams p;
      p.loop = i;
      const HandleInflation h(c.cover, c.safe.mesh, c.cover.mesh.positions(), loops, p);
      check(c, h);
    }
  }
}

// Band faces at t = 1 whose normal does not point out of the tube: compared with the torus's
// own outward direction at the face's chart centroid (y shifted across the cut). Every face
// counts, those round a ramification point on or near the loop included.
int inward_faces(const HandleInflation& h) {
  const std::vector<Vec3> x = h.positions(1);
  const SurfaceMesh& band = h.band().mesh;
  const SurfaceFrame& f = h.frame();
  int inward = 0;
  for (int j = 0; j < band.num_faces(); ++j) {
    Eigen::Vector2d q = Eigen::Vector2d::Zero();
    Vec3 p[3];
    for (int k = 0; k < 3; ++k) {
      q += (h.chart().xy()[band.triangle(j)[k]] + Eigen::Vector2d(0, h.chart().corner_shift()[j][k])) / 3;
      p[k] = x[h.band().vertex[band.triangle(j)[k]]];
    }
    if (h.swapped()) q = Eigen::Vector2d(1 - q.x(), -q.y());
    const Vec3 on = half_torus_point(f, h.major_radius(), h.minor_radius(), q.x(), q.y());
    const double around = 2 * std::numbers::pi * q.y();
    const Vec3 core = f.centre + h.major_radius() * (std::cos(around) * f.u + std::sin(around) * f.v);
    inward += !((p[1] - p[0]).cross(p[2] - p[0]).dot(on - core) > 0);
  }
  return inward;
}

}  // namespace

TEST(AnimateHandle, CoverLoopsAreSimpleClosedGeneratorsOfEveryComponent) {
  for (const Scene& s : {torus_pair(), sphere_thirds(), bcs_test::realize_scene("torus", 600, 3, {})}) {
    const VerifiedCover& c = s.cover();
    const std::vector<std::vector<int>> loops = cover_handle_loops(c.cover, c.safe.mesh);
    EXPECT_EQ(static_cast<int>(loops.size()), 2 * c.report.handles);  // 2 g per component, over all
    for (const std::vector<int>& loop : loops) {
      EXPECT_TRUE(is_closed_primal_loop(c.cover.mesh, loop));
      const std::vector<int> v = loop_vertices(c.cover.mesh, loop);
      EXPECT_EQ(std::set<int>(v.begin(), v.end()).size(), v.size());
    }
  }
}

// The loops form a basis of the cover's homology (Z_2 intersections with tree-cotree's dual
// loops have full rank) and keep clear of every ramification point, by edge-path distance:
// measured 4.1, 1.8 and 4.0 mean edges on the three scenes (the penalty is soft: on the
// sphere with six points two loops pass nearer than kLoopClearanceRings).
TEST(AnimateHandle, CoverLoopsAreABasisClearOfRamificationPoints) {
  for (const Scene& s : {torus_pair(), sphere_thirds(), torus_pair_n4()}) {
    const VerifiedCover& c = s.cover();
    SCOPED_TRACE("N = " + std::to_string(c.cover.N));
    const std::vector<std::vector<int>> loops = cover_handle_loops(c.cover, c.safe.mesh);
    const HomologyBasis b = homology_generators(c.cover.mesh);
    std::vector<std::vector<int>> pairing(loops.size(), std::vector<int>(b.dual_loops.size()));
    for (size_t i = 0; i < loops.size(); ++i)
      for (size_t j = 0; j < b.dual_loops.size(); ++j) pairing[i][j] = intersection_mod2(c.cover.mesh, b.dual_loops[j], loops[i]);
    EXPECT_EQ(bcs::test::rank_mod2(pairing), static_cast<int>(loops.size()));
    const std::vector<double> length = cover_halfedge_lengths(c.cover, c.safe.mesh);
    double mean = 0;
    for (double l : length) mean += l / static_cast<double>(length.size());
    const std::vector<double> d = edge_distances(c.cover.mesh, length, ramification_points(c.cover));
    double nearest = INFINITY;
    for (const std::vector<int>& loop : loops)
      for (int v : loop_vertices(c.cover.mesh, loop)) nearest = std::min(nearest, d[v]);
    EXPECT_GE(nearest, 1.5 * mean);
  }
}

TEST(AnimateHandle, FramesAreManifoldFixedStaysAndTheHalfTorusIsReached) {
  for_default_handles([](const VerifiedCover& c, const HandleInflation& h) {
    ASSERT_TRUE(h.ready());
    EXPECT_GT(h.num_transition(), 0);
    expect_inflation_contract(c, h);
  });
}

// What is checked of the automatic choice, on both scenes and every loop: the band is a
// cylinder holding the loop inside (every loop vertex interior), its boundaries lie beyond
// the loop and within width / 2 plus one edge of it; the chart is one-to-one with the
// surface's orientation; the half torus is embedded (tube radius below the centre circle's)
// and the band lies on it at t = 1 without two faces crossing, every face facing outwards.
TEST(AnimateHandle, DefaultsAreSensibleOnATorusPairAndOnASphereWithThirds) {
  for_default_handles([](const VerifiedCover& c, const HandleInflation& h) {
    const double rho = bounds_of(c.safe.mesh.positions()).radius;
    const std::vector<double> length = cover_halfedge_lengths(c.cover, c.safe.mesh);
    const HandleInflationParams r = h.resolved().handle;
    ASSERT_TRUE(r.width && r.transition && r.outer_radius && r.inner_radius && r.centre && r.axis);
    EXPECT_EQ(*r.transition, *r.width);
    EXPECT_GT(*r.inner_radius, 0);
    EXPECT_LT(h.minor_radius(), h.major_radius());
    const SurfaceMesh& band = h.band().mesh;
    EXPECT_EQ(region_shape_problem(band, 0, 2), "");
    for (int v : h.loop()) {
      ASSERT_GE(h.band().local[v], 0);
      EXPECT_FALSE(band.is_boundary_vertex(h.band().local[v]));
    }
    const std::vector<double> d = edge_distances(c.cover.mesh, length, h.loop());
    double longest = 0;
    for (double l : length) longest = std::max(longest, l);
    for (const std::vector<int>* side : {&h.chart().loop_a(), &h.chart().loop_b()})
      for (int v : *side) EXPECT_TRUE(d[h.band().vertex[v]] > 0 && d[h.band().vertex[v]] <= 0.5 * *r.width * rho + longest);
    const std::vector<Eigen::Vector2d>& xy = h.chart().xy();
    int folded = 0;
    for (int f = 0; f < band.num_faces(); ++f) {
      Eigen::Vector2d q[3];
      for (int k = 0; k < 3; ++k) q[k] = xy[band.triangle(f)[k]] + Eigen::Vector2d(0, h.chart().corner_shift()[f][k]);
      folded += !(bcs_test::signed_area(q[0], q[1], q[2]) > 0);
    }
    EXPECT_EQ(folded, 0);
    EXPECT_EQ(band_crossings(h.positions(1), h), 0);
    EXPECT_EQ(inward_faces(h), 0);
  });
}

TEST(AnimateHandle, BadLoopsAndValuesAreRefused) {
  const Scene s = torus_pair();
  const VerifiedCover& c = s.cover();
  const std::vector<Vec3>& rest = c.cover.mesh.positions();
  const std::vector<std::vector<int>> loops = cover_handle_loops(c.cover, c.safe.mesh);
  const auto refused = [&](const HandleInflationParams& p) {
    return bcs_test::cover_error_of([&] { HandleInflation(c.cover, c.safe.mesh, rest, loops, p); });
  };
  HandleInflationParams p;
  p.loop = 4;
  EXPECT_EQ(refused(p), "handle loop 4 does not exist: the cover has 4 handle loops, 0 to 3");
  p.loop = 1;
  const HandleInflation automatic(c.cover, c.safe.mesh, rest, loops, p);
  p.width = 5;
  EXPECT_NE(refused(p).find("the band of width 5 radii round handle loop 1 is not a cylinder ("), std::string::npos) << refused(p);
  EXPECT_NE(refused(p).find("): choose a smaller width (the automatic one is " +
                            short_number(*automatic.resolved().handle.width) + " radii)"),
            std::string::npos);
  p.width = 0;
  EXPECT_EQ(refused(p), "the band width 0 is not a finite number > 0");
  p.width.reset();
  p.transition = INFINITY;
  EXPECT_EQ(refused(p), "the transition width inf is not a finite number >= 0");
  p.transition.reset();
  p.inner_radius = 0.5;
  p.outer_radius = 0.4;
  EXPECT_EQ(refused(p), "the inner radius 0.5 is not smaller than the outer radius 0.4");
  p.inner_radius = -0.1;
  EXPECT_EQ(refused(p), "the inner radius -0.1 is not a finite number > 0");
  p.inner_radius.reset();
  p.outer_radius.reset();
  p.axis = {0, 0, 0};
  EXPECT_EQ(refused(p), "the half torus axis is the zero vector: give a direction");
  const Scene sphere = bcs_test::realize_scene("icosphere", 320, 2, {{0, 1}, {5, 1}, {20, 1}, {40, 1}});
  EXPECT_TRUE(cover_handle_loops(sphere.cover().cover, sphere.cover().safe.mesh).size() == 2);  // genus 1: loops exist
  const Scene plain = bcs_test::realize_scene("icosphere", 320, 2, {{0, 2}, {5, 2}});  // two spheres
  EXPECT_EQ(bcs_test::cover_error_of([&] {
              HandleInflation(plain.cover().cover, plain.cover().safe.mesh, plain.cover().cover.mesh.positions(), {}, {});
            }),
            "this cover has no handle (every component is a sphere), so there is no handle loop to inflate");
}

TEST(AnimateHandle, WithoutTransitionTheBandMovesOnItsOwn) {
  const Scene s = torus_pair();
  const VerifiedCover& c = s.cover();
  const std::vector<std::vector<int>> loops = cover_handle_loops(c.cover, c.safe.mesh);
  HandleInflationParams p;
  p.loop = 0;
  p.transition = 0;
  const HandleInflation h(c.cover, c.safe.mesh, c.cover.mesh.positions(), loops, p);
  EXPECT_EQ(h.num_transition(), 0);
  int joining = 0;
  for (size_t f = 0; f < h.face_parts().size(); ++f) {
    if (h.face_parts()[f] != MorphPart::transition) continue;
    ++joining;
    int region = 0, fixed = 0;
    for (int v : c.cover.mesh.triangle(static_cast<int>(f))) {
      region += h.vertex_parts()[v] == MorphPart::region;
      fixed += h.vertex_parts()[v] == MorphPart::fixed;
    }
    EXPECT_TRUE(region > 0 && fixed > 0) << f;
  }
  EXPECT_GT(joining, 0);
  expect_inflation_contract(c, h);
}

TEST(AnimateHandle, RetargetSteppingAndNewRestPosesMatchFreshInflations) {
  const Scene s = sphere_thirds();
  const VerifiedCover& c = s.cover();
  const std::vector<std::vector<int>> loops = cover_handle_loops(c.cover, c.safe.mesh);
  InflationParams p;
  p.kind = InflationKind::handle;
  p.handle.loop = 3;
  HandleInflation h(c.cover, c.safe.mesh, c.cover.mesh.positions(), loops, p.handle, Factorise::in_steps);
  EXPECT_FALSE(h.ready());
  while (!h.prepare(0)) {
  }
  const HandleInflation now(c.cover, c.safe.mesh, c.cover.mesh.positions(), loops, p.handle);
  EXPECT_EQ(h.positions(0.4), now.positions(0.4));  // bit for bit
  p.handle.outer_radius = 1.0;
  p.handle.inner_radius = 0.5;
  p.handle.spin_deg = -30;
  p.handle.centre = {0.1, 0.2, 0.3};
  EXPECT_TRUE(h.retarget(p));
  const HandleInflation fresh(c.cover, c.safe.mesh, c.cover.mesh.positions(), loops, p.handle);
  const std::vector<Vec3> a = h.positions(0.7), b = fresh.positions(0.7);
  for (size_t v = 0; v < a.size(); ++v) ASSERT_LT((a[v] - b[v]).norm(), 1e-12) << v;
  InflationParams other = p;
  other.handle.width = 0.2;
  EXPECT_FALSE(h.retarget(other));
  other = p;
  other.handle.loop = 2;
  EXPECT_FALSE(h.retarget(other));
  const std::vector<Vec3> laplacian =
      laplacian_realization(c.cover, c.safe.mesh, layer_placement(c.safe.mesh, 3, {}), kDefaultConnectionThreshold).positions;
  h.set_rest(laplacian);
  EXPECT_EQ(h.positions(0), laplacian);
  const HandleInflation on_laplacian(c.cover, c.safe.mesh, laplacian, loops, p.handle);
  const std::vector<Vec3> d = h.positions(1), e = on_laplacian.positions(1);
  for (size_t v = 0; v < d.size(); ++v) ASSERT_LT((d[v] - e[v]).norm(), 1e-12) << v;
  expect_inflation_contract(c, on_laplacian);
}
