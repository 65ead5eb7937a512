// The fiber of a picked point (core/cover/fiber.h): N points over a point inside a face,
// gcd(k, N) lifts over a vertex of index k/N, each a real cover point over the picked one.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <set>

#include "core/common/error.h"
#include "core/cover/fiber.h"
#include "core/scene/scene.h"

using namespace bcs;

namespace {

// A regular vertex of the cover base (k = 0) and a singular one with index numerator `k`.
int regular_vertex(const VerifiedCover& vc) {
  for (int v = 0; v < vc.safe.mesh.num_vertices(); ++v)
    if (vc.safe.k[v] == 0) return v;
  return -1;
}
int vertex_with_k(const VerifiedCover& vc, int k) {
  for (int v = 0; v < vc.safe.mesh.num_vertices(); ++v)
    if (vc.safe.k[v] == k) return v;
  return -1;
}

// Every point is a cover point over base vertex v: on its layer's face over a face of v's
// fan, with that face's direction, at a corner that is one of v's lifts; no lift twice.
void expect_lifts_of(const VerifiedCover& vc, int v, const std::vector<FiberPoint>& points) {
  const BranchedCover& c = vc.cover;
  std::set<int> lifts;
  for (const FiberPoint& p : points) {
    ASSERT_GE(p.layer, 0);
    EXPECT_EQ(p.cover_face, c.cover_face(p.layer, p.base_face));
    EXPECT_EQ(p.direction, c.direction(p.cover_face));
    const auto& tri = c.mesh.triangle(p.cover_face);
    EXPECT_NE(std::find(tri.begin(), tri.end(), p.cover_vertex), tri.end()) << "the lift is a corner of its face";
    EXPECT_EQ(c.base_vertex[p.cover_vertex], v);
    lifts.insert(p.cover_vertex);
  }
  EXPECT_EQ(lifts.size(), points.size()) << "each lift once";
  const std::vector<int> over = c.cover_vertices_over(v);
  EXPECT_EQ(lifts, std::set<int>(over.begin(), over.end())) << "every lift of v";
}

}  // namespace

TEST(CoverFiber, TwoFoldTorusCoverHasOnePointOverEachSingularityAndTwoElsewhere) {
  const Scene s;  // torus, N = 2, singularities +-1/2
  const VerifiedCover& vc = s.cover();
  for (int k : {1, -1}) {
    const int v = vertex_with_k(vc, k);
    ASSERT_GE(v, 0);
    const Fiber fb = vertex_fiber(vc, v);
    EXPECT_EQ(fb.from, FiberOrigin::base);
    EXPECT_EQ(fb.base_vertex, v);
    EXPECT_EQ(fb.k, k);
    ASSERT_EQ(fb.count(), 1) << "gcd(1, 2) = 1 point over a vertex of index 1/2";
    expect_lifts_of(vc, v, fb.points);
  }
  const int r = regular_vertex(vc);
  const Fiber regular = vertex_fiber(vc, r);
  EXPECT_EQ(regular.count(), 2);
  expect_lifts_of(vc, r, regular.points);
}

TEST(CoverFiber, FourFoldCoverHasGcdLiftsOverIndexOneHalf) {
  Scene s;
  s.set_n(4);  // the +-1/2 pair becomes k = +-2 of N = 4
  const VerifiedCover& vc = s.cover();
  for (int k : {2, -2}) {
    const int v = vertex_with_k(vc, k);
    ASSERT_GE(v, 0);
    const Fiber fb = vertex_fiber(vc, v);
    EXPECT_EQ(fb.k, k);
    ASSERT_EQ(fb.count(), 2) << "gcd(2, 4) = 2 lifts";
    expect_lifts_of(vc, v, fb.points);
    EXPECT_EQ(vertex_lifts(vc.cover, vc.safe.mesh, v).size(), 2u);
  }
  const int r = regular_vertex(vc);
  EXPECT_EQ(vertex_fiber(vc, r).count(), 4);
  expect_lifts_of(vc, r, vertex_fiber(vc, r).points);
}

TEST(CoverFiber, PointInsideAFaceHasOnePointPerLayerCarryingEachDirectionOnce) {
  Scene s;
  s.set_n(4);
  const VerifiedCover& vc = s.cover();
  const int f = vc.safe.mesh.num_faces() / 2;
  const Fiber fb = fiber_at(vc, -1, f, {0.5, 0.3, 0.2});
  EXPECT_EQ(fb.base_vertex, -1) << "no corner weighs over 0.75: no snap";
  EXPECT_EQ(fb.base_face, f);
  ASSERT_EQ(fb.count(), 4);
  std::vector<int> directions;
  for (int l = 0; l < 4; ++l) {
    const FiberPoint& p = fb.points[l];
    EXPECT_EQ(p.layer, l);
    EXPECT_EQ(p.base_face, f);
    EXPECT_EQ(p.cover_face, vc.cover.cover_face(l, f));
    EXPECT_EQ(p.cover_vertex, -1);
    EXPECT_EQ(vc.cover.base_face(p.cover_face), f);
    directions.push_back(p.direction);
  }
  std::sort(directions.begin(), directions.end());
  EXPECT_EQ(directions, (std::vector<int>{0, 1, 2, 3}));
}

TEST(CoverFiber, PointNearACornerSnapsToItsVertex) {
  const Scene s;
  const VerifiedCover& vc = s.cover();
  const int f = 7;
  const auto& tri = vc.safe.mesh.triangle(f);
  const Fiber near = fiber_at(vc, -1, f, {0.1, 0.1, 0.8});
  EXPECT_EQ(near.base_vertex, tri[2]);
  EXPECT_EQ(near.k, vc.safe.k[tri[2]]);
  expect_lifts_of(vc, tri[2], near.points);
  EXPECT_EQ(fiber_at(vc, -1, f, {0.15, 0.15, 0.7}).base_vertex, -1);
}

TEST(CoverFiber, PointPickedOnALayerIsItselfAndTheBasePointUnderIt) {
  Scene s;
  s.set_n(3);
  const VerifiedCover& vc = s.cover();
  const int f = 11;
  const Fiber fb = fiber_at(vc, 1, f, {1.0 / 3, 1.0 / 3, 1.0 / 3});
  EXPECT_EQ(fb.from, FiberOrigin::cover);
  EXPECT_EQ(fb.count(), 1);
  ASSERT_EQ(fb.points.size(), 2u);
  EXPECT_EQ(fb.points[0].layer, -1);
  EXPECT_EQ(fb.points[0].base_face, f);
  EXPECT_EQ(fb.points[0].cover_face, -1);
  EXPECT_EQ(fb.points[1].layer, 1);
  EXPECT_EQ(fb.points[1].cover_face, vc.cover.cover_face(1, f));
  EXPECT_EQ(fb.points[1].direction, vc.cover.direction(vc.cover.cover_face(1, f)));
  // At a corner, the picked layer's lift of that vertex.
  const Fiber corner = fiber_at(vc, 2, f, {1, 0, 0});
  const int cv = corner.points[1].cover_vertex;
  EXPECT_EQ(cv, vc.cover.mesh.triangle(vc.cover.cover_face(2, f))[0]);
  EXPECT_EQ(vc.cover.base_vertex[cv], vc.safe.mesh.triangle(f)[0]);
}

// On a realization the layers no longer lie over the base: the whole fiber, the base point
// first, then every lift as a click on the base gives them.
TEST(CoverFiber, PointPickedOnARealizationIsTheWholeFiberOverIt) {
  Scene s;
  s.set_n(3);
  const VerifiedCover& vc = s.cover();
  const int f = 11;
  const Fiber fb = realized_fiber_at(vc, 1, f, {0.2, 0.3, 0.5});
  EXPECT_EQ(fb.from, FiberOrigin::realized);
  EXPECT_EQ(fb.count(), 3);
  ASSERT_EQ(fb.points.size(), 4u);
  EXPECT_EQ(fb.points[0].layer, -1);
  EXPECT_EQ(fb.points[0].base_face, f);
  for (int l = 0; l < 3; ++l) {
    EXPECT_EQ(fb.points[1 + l].layer, l);
    EXPECT_EQ(fb.points[1 + l].cover_face, vc.cover.cover_face(l, f));
  }
  EXPECT_EQ(fb.bary, (std::array<double, 3>{0.2, 0.3, 0.5}));
  // Snapped to a corner: that vertex's lifts, as vertex_fiber gives them.
  const Fiber corner = realized_fiber_at(vc, 0, f, {0.9, 0.05, 0.05});
  const Fiber lifts = vertex_fiber(vc, vc.safe.mesh.triangle(f)[0]);
  EXPECT_EQ(corner.base_vertex, vc.safe.mesh.triangle(f)[0]);
  ASSERT_EQ(corner.count(), lifts.count());
  for (int i = 0; i < lifts.count(); ++i) EXPECT_EQ(vc.cover.base_vertex[corner.points[1 + i].cover_vertex], corner.base_vertex);
  EXPECT_THROW(realized_fiber_at(vc, 3, f, {1, 0, 0}), Error);
}

TEST(CoverFiber, UnknownFaceLayerOrVertexIsRefusedInOneLine) {
  const Scene s;
  const VerifiedCover& vc = s.cover();
  const int F = vc.safe.mesh.num_faces();
  EXPECT_THROW(fiber_at(vc, -1, F, {1, 0, 0}), Error);
  EXPECT_THROW(fiber_at(vc, -1, -1, {1, 0, 0}), Error);
  EXPECT_THROW(fiber_at(vc, 2, 0, {1, 0, 0}), Error);  // N = 2: layers 0 and 1
  try {
    vertex_fiber(vc, vc.safe.mesh.num_vertices());
    FAIL() << "no throw";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("does not exist on the cover base"), std::string::npos) << e.what();
  }
}

TEST(CoverFiber, OriginNamesAreTheBridgeWords) {
  EXPECT_STREQ(enum_name(kFiberOriginNames, FiberOrigin::base), "base");
  EXPECT_EQ(parse_enum(kFiberOriginNames, "cover", "fiber origin"), FiberOrigin::cover);
}

TEST(CoverFiber, NameTableListsItsChoicesForMessages) {
  EXPECT_EQ(enum_choices(kFiberOriginNames), "base, cover or realized");
  EXPECT_EQ(enum_choices(kFiberOriginNames, "'"), "'base', 'cover' or 'realized'");
  EXPECT_EQ(find_enum(kFiberOriginNames, "cover"), FiberOrigin::cover);
  EXPECT_FALSE(find_enum(kFiberOriginNames, "layer").has_value());
  try {
    parse_enum(kFiberOriginNames, "layer", "fiber origin");
    FAIL() << "no throw";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "fiber origin must be base, cover or realized, got 'layer'");
  }
}
