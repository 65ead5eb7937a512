#include <gtest/gtest.h>

#include <random>

#include "core/common/error.h"
#include "core/cover/cover_layout.h"
#include "core/realize/exact_predicates.h"
#include "core/realize/layer_placement.h"
#include "core/realize/self_intersections.h"
#include "core/realize/triangle_intersection.h"
#include "tests/core/realize_test_support.h"

using namespace bcs;

namespace {

using i128 = __int128;
int sign128(i128 x) { return (x > 0) - (x < 0); }

// Exact references on integer coordinates (below 2^40, so every double input is exact and the
// determinants fit in 128 bits while the doubles' products round).
int orient3d_reference(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  i128 u[3], v[3], w[3];
  for (int i = 0; i < 3; ++i) {
    u[i] = static_cast<i128>(b[i]) - static_cast<i128>(a[i]);
    v[i] = static_cast<i128>(c[i]) - static_cast<i128>(a[i]);
    w[i] = static_cast<i128>(d[i]) - static_cast<i128>(a[i]);
  }
  return sign128(u[0] * (v[1] * w[2] - v[2] * w[1]) + u[1] * (v[2] * w[0] - v[0] * w[2]) + u[2] * (v[0] * w[1] - v[1] * w[0]));
}

// Two triangles as a soup: ids 0-2 and 3-5 unless `shared` makes the second reuse vertex 0.
long long pair_count(std::array<Vec3, 3> s, std::array<Vec3, 3> t, bool shared = false) {
  std::vector<Vec3> p(s.begin(), s.end());
  p.insert(p.end(), t.begin(), t.end());
  std::vector<std::array<int, 3>> tri{{0, 1, 2}, {3, 4, 5}};
  if (shared) tri[1][0] = 0;
  return count_self_intersections(p, tri);
}

const std::array<Vec3, 3> kFloor{Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(0, 2, 0)};

}  // namespace

TEST(RealizePredicates, NearlyCoplanarPointsGetTheExactSign) {
  // Points on the plane x + y + z = C with coordinates near 2^40, the fourth nudged off it
  // by -1, 0 or +1: the doubles' determinant is rounding noise, the sign must still be exact.
  std::mt19937_64 rng(11);
  std::uniform_int_distribution<long long> coord(0, 1LL << 40);
  const double C = 3.0 * (1LL << 40);
  auto on_plane = [&] {
    const double x = static_cast<double>(coord(rng)), y = static_cast<double>(coord(rng));
    return Vec3(x, y, C - x - y);
  };
  int filtered_wrong = 0, zeros = 0;
  for (int i = 0; i < 3000; ++i) {
    const Vec3 a = on_plane(), b = on_plane(), c = on_plane();
    const Vec3 d = on_plane() + Vec3(0, 0, static_cast<double>(i % 3 - 1));
    const int want = orient3d_reference(a, b, c, d);
    ASSERT_EQ(orient3d(a, b, c, d), want) << i;
    ASSERT_EQ(orient3d_exact(a, b, c, d), want) << i;
    const Vec3 u = b - a, v = c - a, w = d - a;
    const double naive = u.dot(v.cross(w));
    filtered_wrong += ((naive > 0) - (naive < 0)) != want;
    zeros += want == 0;
  }
  EXPECT_GT(filtered_wrong, 100);  // the plain evaluation is often wrong here: the case is hard
  EXPECT_GT(zeros, 500);
}

TEST(RealizePredicates, Orient2dOnShewchuksNearlyCollinearGrid) {
  // (0.5 + i ulp, 0.5 + j ulp) against (12, 12) and (24, 24): scaled by 2^53 every coordinate
  // is an integer, and the exact sign is that of j - i.
  const double ulp = 0x1p-53;
  for (int i = 0; i < 64; ++i)
    for (int j = 0; j < 64; ++j) {
      const double ax = 0.5 + i * ulp, ay = 0.5 + j * ulp;
      const int want = (j > i) - (j < i);
      ASSERT_EQ(orient2d(ax, ay, 12, 12, 24, 24), want) << i << " " << j;
      ASSERT_EQ(orient2d_exact(ax, ay, 12, 12, 24, 24), want) << i << " " << j;
    }
}

TEST(RealizeSelfIntersections, ConstructedPairs) {
  const double nudge = 0x1p-50;  // a few ulps of the coordinates near 1 and 2
  // Crossing: the second triangle pierces the first.
  EXPECT_EQ(pair_count(kFloor, {Vec3(0.5, 0.5, -1), Vec3(0.6, 0.5, 1), Vec3(0.5, 0.6, 1)}), 1);
  // Touching: a corner on the other's face; lifted by 2^-50 they are apart.
  EXPECT_EQ(pair_count(kFloor, {Vec3(0.5, 0.5, 0), Vec3(0.5, 0.5, 1), Vec3(1, 0.5, 1)}), 1);
  EXPECT_EQ(pair_count(kFloor, {Vec3(0.5, 0.5, nudge), Vec3(0.5, 0.5, 1), Vec3(1, 0.5, 1)}), 0);
  // Touching: an edge crosses the other's edge at (1, 0, 0) and nothing else meets.
  EXPECT_EQ(pair_count(kFloor, {Vec3(1, -1, -1), Vec3(1, 1, 1), Vec3(1, -1, 1)}), 1);
  EXPECT_EQ(pair_count(kFloor, {Vec3(1, -1, -1 + nudge), Vec3(1, 1, 1 + nudge), Vec3(1, -1, 1)}), 0);
  // Coplanar: overlapping, one inside the other, meeting at one corner, apart.
  EXPECT_EQ(pair_count(kFloor, {Vec3(0.5, 0.5, 0), Vec3(3, 0.5, 0), Vec3(0.5, 3, 0)}), 1);
  EXPECT_EQ(pair_count(kFloor, {Vec3(0.2, 0.2, 0), Vec3(0.4, 0.2, 0), Vec3(0.2, 0.4, 0)}), 1);
  EXPECT_EQ(pair_count({Vec3(0.2, 0.2, 0), Vec3(0.4, 0.2, 0), Vec3(0.2, 0.4, 0)}, kFloor), 1);
  EXPECT_EQ(pair_count(kFloor, {Vec3(2, 0, 0), Vec3(3, 0, 0), Vec3(2, 1, 0)}), 1);
  EXPECT_EQ(pair_count(kFloor, {Vec3(2 + nudge, 0, 0), Vec3(3, 0, 0), Vec3(2, 1, 0)}), 0);
  EXPECT_EQ(pair_count(kFloor, {Vec3(5, 0, 0), Vec3(7, 0, 0), Vec3(5, 2, 0)}), 0);
  // Coincident copies (distinct vertex ids at the same places) meet everywhere.
  EXPECT_EQ(pair_count(kFloor, kFloor), 1);
  // Sharing a vertex id: adjacent, never counted, even when they also cross.
  EXPECT_EQ(pair_count(kFloor, {Vec3(0, 0, 0), Vec3(1, 1, 1), Vec3(1, 1, -1)}, true), 0);
  EXPECT_EQ(pair_count(kFloor, kFloor, true), 0);
  // Degenerate: a vertical segment (three collinear corners) through the floor, and beside it.
  EXPECT_EQ(pair_count(kFloor, {Vec3(0.5, 0.5, -1), Vec3(0.5, 0.5, 1), Vec3(0.5, 0.5, 0.3)}), 1);
  EXPECT_EQ(pair_count(kFloor, {Vec3(3, 0.5, -1), Vec3(3, 0.5, 1), Vec3(3, 0.5, 0.3)}), 0);
  EXPECT_EQ(pair_count({Vec3(1, 0, -1), Vec3(1, 0, 1), Vec3(1, 0, 0)}, {Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(3, 0, 0)}), 1);
  EXPECT_EQ(pair_count({Vec3(1, 0, -1), Vec3(1, 0, 1), Vec3(1, 0, 0)}, {Vec3(0, 1, 0), Vec3(2, 1, 0), Vec3(3, 1, 0)}), 0);
}

TEST(RealizeSelfIntersections, TreeFindsWhatBruteForceFinds) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0, 4), small(-0.4, 0.4);
  std::vector<Vec3> p;
  std::vector<std::array<int, 3>> t;
  for (int i = 0; i < 700; ++i) {
    const Vec3 c(u(rng), u(rng), u(rng));
    const int n = static_cast<int>(p.size());
    for (int k = 0; k < 3; ++k) p.push_back(c + Vec3(small(rng), small(rng), small(rng)));
    // Every fifth triangle reuses a vertex of the one before (adjacent pairs must be skipped).
    t.push_back({i % 5 == 4 ? n - 1 : n, n + 1, n + 2});
  }
  std::vector<std::pair<int, int>> brute;
  for (int i = 0; i < 700; ++i)
    for (int j = i + 1; j < 700; ++j) {
      bool adjacent = false;
      for (int a : t[i]) adjacent = adjacent || a == t[j][0] || a == t[j][1] || a == t[j][2];
      if (!adjacent && triangles_intersect({&p[t[i][0]], &p[t[i][1]], &p[t[i][2]]}, {&p[t[j][0]], &p[t[j][1]], &p[t[j][2]]}))
        brute.emplace_back(i, j);
    }
  EXPECT_GT(brute.size(), 100u);
  EXPECT_EQ(self_intersecting_pairs(p, t), brute);
}

TEST(RealizeSelfIntersections, LayersApartHaveNoneColocatedLayersMany) {
  // No singularity: three disjoint copies of the torus (no stitched vertex, nothing between layers).
  const Scene s = bcs_test::realize_scene("torus", 600, 3, {});
  const CoverStage& c = s.cover();
  ASSERT_EQ(c.report.components, 3);
  const std::vector<std::array<int, 3>>& t = c.cover.mesh.triangles();
  EXPECT_EQ(count_self_intersections(c.safe.mesh), 0);
  const double r = bounds_of(c.safe.mesh.positions()).radius;
  EXPECT_EQ(count_self_intersections(stacked_positions(c.cover, 2.5 * r), t), 0);          // stacked
  const std::vector<LayerTransform> turns{{{r, 0, 0}, {30, 0, 0}, 1}, {{}, {0, 45, 10}, 0.8}, {{0, -r, 0}, {0, 0, 90}, 1.2}};
  EXPECT_EQ(count_self_intersections(placed_positions(c.cover, c.safe.mesh, layer_placement(c.safe.mesh, 3, turns, 3.0)), t),
            0);  // exploded: spread further, each layer turned and scaled
  // Colocated: each face's three copies coincide pairwise, and touch their copies' neighbours.
  EXPECT_GE(count_self_intersections(c.cover.mesh), 3LL * c.safe.mesh.num_faces());
  // Stacked too close: the copies of the torus pass through each other.
  EXPECT_GT(count_self_intersections(stacked_positions(c.cover, 0.3 * r), t), 0);
}

TEST(RealizeSelfIntersections, StitchedCoverMatchesBruteForce) {
  // A cover with stitches: the count in the tree equals the all-pairs count, colocated and stacked.
  const Scene s = bcs_test::realize_scene("torus", 400, 2, {{10, 1}, {100, -1}});
  const CoverStage& c = s.cover();
  const double r = bounds_of(c.safe.mesh.positions()).radius;
  for (const std::vector<Vec3>& p : {c.cover.mesh.positions(), stacked_positions(c.cover, 1.5 * r)}) {
    const std::vector<std::array<int, 3>>& t = c.cover.mesh.triangles();
    long long brute = 0;
    for (size_t i = 0; i < t.size(); ++i)
      for (size_t j = i + 1; j < t.size(); ++j) {
        bool adjacent = false;
        for (int a : t[i]) adjacent = adjacent || a == t[j][0] || a == t[j][1] || a == t[j][2];
        if (!adjacent && triangles_intersect({&p[t[i][0]], &p[t[i][1]], &p[t[i][2]]}, {&p[t[j][0]], &p[t[j][1]], &p[t[j][2]]}))
          ++brute;
      }
    EXPECT_GT(brute, 0);
    EXPECT_EQ(count_self_intersections(p, t), brute);
  }
}

TEST(RealizeSelfIntersections, BadInputIsRefused) {
  std::vector<Vec3> p(kFloor.begin(), kFloor.end());
  EXPECT_THROW(count_self_intersections(p, {{0, 1, 3}}), MeshError);
  p[1].x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(count_self_intersections(p, {{0, 1, 2}}), MeshError);
  EXPECT_EQ(count_self_intersections({}, {}), 0);
}
