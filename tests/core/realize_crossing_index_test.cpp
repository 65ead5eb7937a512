// The exact check of a move on the triangles it moves (core/realize/crossing_index.h): what
// it counts is what the whole-mesh functions of self_intersections.h count for the same
// triangles, on random soups and on a preset's station moved without routing.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>

#include "core/common/error.h"
#include "core/realize/crossing_index.h"
#include "core/realize/self_intersections.h"
#include "core/realize/tube_realization.h"
#include "tests/core/realize_tube_test_support.h"

using namespace bcs;

namespace {

using Triangles = std::vector<std::array<int, 3>>;

// Triangles whose corners `after` places elsewhere than `before` (what moved_by must find).
std::vector<int> moved_between(const std::vector<Vec3>& before, const std::vector<Vec3>& after, const Triangles& t) {
  std::vector<int> moved;
  for (int f = 0; f < static_cast<int>(t.size()); ++f)
    for (int v : t[f])
      if (before[v] != after[v]) {
        moved.push_back(f);
        break;
      }
  return moved;
}

// Everything the index answers for `after`, against the whole-mesh functions.
void expect_as_the_whole_count(const CrossingIndex& index, const std::vector<Vec3>& before, const std::vector<Vec3>& after,
                               const Triangles& t) {
  const std::vector<int> moved = index.moved_by(after);
  EXPECT_EQ(moved, moved_between(before, after, t));
  const long long at = count_intersections_of(after, t, moved), now = count_intersections_of(before, t, moved);
  EXPECT_EQ(index.crossings_at(after, moved), at);
  EXPECT_EQ(index.crossings_now(moved), now);
  for (long long stop : {0LL, 1LL, now, at - 1})
    if (stop >= 0) EXPECT_EQ(index.crossings_at(after, moved, stop), std::min(at, stop + 1)) << stop;
  EXPECT_EQ(index.adds_crossings(after), at > now);
}

}  // namespace

TEST(RealizeCrossingIndex, RandomMovesCountAsTheWholeCount) {
  // A soup of small triangles (every fifth shares a vertex with the one before), then moves
  // of a few vertices at a time, each adopted by update(): the index must answer as the
  // whole-mesh count for every move, and after update() hold the whole mesh's pairs.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 4), small(-0.4, 0.4);
  std::vector<Vec3> p;
  Triangles t;
  for (int i = 0; i < 600; ++i) {
    const Vec3 c(u(rng), u(rng), u(rng));
    const int n = static_cast<int>(p.size());
    for (int k = 0; k < 3; ++k) p.push_back(c + Vec3(small(rng), small(rng), small(rng)));
    t.push_back({i % 5 == 4 ? n - 1 : n, n + 1, n + 2});
  }
  CrossingIndex index(p, t);
  EXPECT_TRUE(index.fits(p, t));
  ASSERT_EQ(index.pairs(), self_intersecting_pairs(p, t));
  ASSERT_GT(index.count(), 50);
  std::uniform_int_distribution<int> vertex(0, static_cast<int>(p.size()) - 1);
  long long added = 0, removed = 0;
  for (int move = 0; move < 12; ++move) {
    SCOPED_TRACE(move);
    std::vector<Vec3> after = p;
    if (move % 2 == 0) {  // vertices pushed one way (crossings made)
      const Vec3 shift(small(rng), small(rng), small(rng));
      for (int k = 0; k < 40 + 20 * move; ++k) after[vertex(rng)] += 2 * shift;
    } else {  // triangles shrunk to a fifth about their centres (crossings undone)
      std::uniform_int_distribution<int> face(0, static_cast<int>(t.size()) - 1);
      for (int k = 0; k < 150; ++k) {
        const std::array<int, 3>& f = t[face(rng)];
        const Vec3 c = (after[f[0]] + after[f[1]] + after[f[2]]) / 3;
        for (int v : f) after[v] = c + 0.2 * (after[v] - c);
      }
    }
    if (move == 5) after[t[3][0]] = p[t[9][1]];  // a corner onto another triangle's corner
    expect_as_the_whole_count(index, p, after, t);
    const long long before = index.count();
    index.update(after);
    p = after;
    EXPECT_TRUE(index.fits(p, t));
    ASSERT_EQ(index.pairs(), self_intersecting_pairs(p, t));
    added += index.count() > before, removed += index.count() < before;
  }
  EXPECT_GT(added, 0);  // the moves both made and removed crossings
  EXPECT_GT(removed, 0);
  EXPECT_TRUE(index.moved_by(p).empty());
  EXPECT_EQ(index.crossings_at(p, {}), 0);
}

TEST(RealizeCrossingIndex, AStationDroppedOntoAnotherCountsAsTheWholeCount) {
  // sphere-4 with station 0 placed on station 1, unrouted: its tubes and shape cross station
  // 1's; the index built for the default layout counts those pairs as the whole count does.
  const TubeRealization r = bcs_test::tube_preset("sphere-4");
  const Triangles& t = r.cover_mesh().triangles();
  const std::vector<Vec3>& home = r.realization.positions;
  ASSERT_TRUE(r.crossings.fits(home, t));  // built by the realization, for its positions
  EXPECT_EQ(r.crossings.count(), 0);
  TubeLayout dropped = r.layout;
  dropped.stations[0].translate = r.layout.stations[1].translate;
  std::vector<Vec3> after = home;
  place_tube_layout(r, r.layout, dropped, after);
  EXPECT_GT(count_intersections_of(after, t, r.crossings.moved_by(after)), 100);
  expect_as_the_whole_count(r.crossings, home, after, t);
  EXPECT_TRUE(r.crossings.adds_crossings(after));
  CrossingIndex index = r.crossings;
  index.update(after);
  EXPECT_EQ(index.pairs(), self_intersecting_pairs(after, t));
  // And back: the dropped layout's index sees the way home remove every crossing.
  EXPECT_FALSE(index.adds_crossings(home));
  EXPECT_EQ(index.crossings_at(home, index.moved_by(home)), 0);
}

TEST(RealizeCrossingIndex, BadInputIsRefused) {
  std::vector<Vec3> p{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
  EXPECT_THROW(CrossingIndex(p, {{0, 1, 3}}), MeshError);
  const CrossingIndex index(p, {{0, 1, 2}});
  std::vector<Vec3> after = p;
  after[1].x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(index.moved_by(after), MeshError);
  EXPECT_THROW(index.moved_by({p[0]}), MeshError);
  EXPECT_FALSE(index.fits({p[0], p[1], Vec3(0, 2, 0)}, {{0, 1, 2}}));
  EXPECT_FALSE(CrossingIndex().fits(p, {{0, 1, 2}}));
}
