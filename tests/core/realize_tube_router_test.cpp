// Re-routing tubes after a station move (issue 10): a moved station is kept out of the other
// stations and the layers, its tubes and the tubes it blocks are routed round what they
// could hit, and the realization then crosses nothing (the exact count) and is still the
// abstract cover.
#include <gtest/gtest.h>

#include <string>

#include "core/realize/realization_presets.h"
#include "core/realize/self_intersections.h"
#include "core/realize/tube_realization.h"
#include "core/realize/tube_router.h"
#include "tests/core/realize_test_support.h"
#include "tests/core/realize_tube_test_support.h"

using namespace bcs;

namespace {

using bcs_test::tube_middle;

TubeRealization preset(const std::string& name) { return bcs_test::tube_preset(name); }

long long crossings(const TubeRealization& r) {
  return count_self_intersections(r.realization.positions, r.cover_mesh().triangles());
}

Vec3 station_at(const TubeRealization& r, int i) {
  const auto& t = r.layout.stations[i].translate;
  return Vec3(t[0], t[1], t[2]);
}

// What a move did: the share of the way the station went, and the crossings after it.
struct Moved {
  double share = 0;
  long long crossings = -1;
};

Moved move_towards(TubeRealization& r, int station, const Vec3& target, double share) {
  const Vec3 from = station_at(r, station), to = from + share * (target - from);
  move_station(r, station, to);
  const auto pairs = self_intersecting_pairs(r.realization.positions, r.cover_mesh().triangles());
  // The index the next move is checked with follows the placed triangles.
  EXPECT_TRUE(r.crossings.fits(r.realization.positions, r.cover_mesh().triangles()));
  EXPECT_EQ(r.crossings.pairs(), pairs);
  return {(station_at(r, station) - from).norm() / (to - from).norm(), static_cast<long long>(pairs.size())};
}

}  // namespace

TEST(RealizeTubeRouter, TheDefaultLayoutsNeedNoRouting) {
  // Every preset's default layout crosses nothing (realize_tubes_test); the router sees no
  // tube touching anything there either, so it leaves those layouts as they are.
  for (const RealizationPreset& p : realization_presets()) {
    SCOPED_TRACE(p.name);
    const TubeRealization r = preset(p.name);
    EXPECT_TRUE(tubes_not_clear(r.clearance, r.layout, 0).empty());
    EXPECT_EQ(r.self_intersections, 0);
  }
}

TEST(RealizeTubeRouter, AStationMovedTowardsAnotherTubeRoutesClear) {
  // Issue 10's case: station 1 of torus-2-two-pairs moved 30% of the way towards the middle of
  // tube (0, 0) gave 118 crossings unrouted and 89 after the push routing. The router stops
  // it short (its tube from layer 0 cannot bend up that steeply) and nothing crosses.
  for (const char* name : {"torus-2-two-pairs", "torus-3-two-pairs"}) {
    SCOPED_TRACE(name);
    TubeRealization r = preset(name);
    const Moved a = move_towards(r, 1, tube_middle(r, 0, 0), 0.3);
    EXPECT_EQ(a.crossings, 0);
    EXPECT_GT(a.share, 0.3);  // measured 0.50 and 0.58
    EXPECT_LT(a.share, 1);
    bcs_test::expect_cover_topology(r.base.verified, r.realization.positions);
    const Moved b = move_towards(r, 0, tube_middle(r, 1, 0), 0.3);  // and then the other station
    EXPECT_EQ(b.crossings, 0);
    EXPECT_GT(b.share, 0.3);
    bcs_test::expect_cover_topology(r.base.verified, r.realization.positions);
  }
}

TEST(RealizeTubeRouter, MovesOnTheSpherePresetsRouteClear) {
  // Each station of sphere-4/6/8/10 moved 30% of the way towards the middle of another
  // station's tube from layer 0: its tubes, and those it blocks, are routed, and the
  // realization crosses nothing and is still the abstract cover.
  for (const char* name : {"sphere-4", "sphere-6", "sphere-8", "sphere-10"}) {
    SCOPED_TRACE(name);
    const TubeRealization home = preset(name);
    const int n = home.components();
    for (int st = 0; st < n; ++st) {
      TubeRealization r = home;
      const int other = (st + 1) % n;
      const Moved m = move_towards(r, st, tube_middle(r, other, 0), 0.3);
      EXPECT_EQ(m.crossings, 0) << "station " << st;
      EXPECT_GT(m.share, 0.5) << "station " << st;
      if (st == 0) bcs_test::expect_cover_topology(r.base.verified, r.realization.positions);
    }
  }
}

TEST(RealizeTubeRouter, AStationIsKeptOutOfAnother) {
  // Dropped onto another station, a station is pushed out of it and its tubes routed.
  TubeRealization r = preset("sphere-6");
  const Vec3 onto = station_at(r, 1);
  move_station(r, 0, onto);
  const double apart = (station_at(r, 0) - station_at(r, 1)).norm();
  EXPECT_GE(apart, r.clearance.station_radius(r.layout, 0) + r.clearance.station_radius(r.layout, 1));
  EXPECT_EQ(station_at(r, 1), onto);
  EXPECT_EQ(crossings(r), 0);
}

TEST(RealizeTubeRouter, AMoveThatCannotRouteIsRefusedOrStopsShortWithANote) {
  TubeRealization r = preset("torus-2-two-pairs");
  const TubeLayout home = r.layout;
  std::string note;
  const Vec3 from = station_at(r, 1), to = from + 0.3 * (tube_middle(r, 0, 0) - from);
  LayerTransform wanted = home.stations[1];
  wanted.translate = {to.x(), to.y(), to.z()};
  const TubeLayout next = station_placed(r, home, 1, wanted, &note);
  EXPECT_NE(next.stations[1], wanted);
  EXPECT_NE(note.find("docking station 1 stopped at"), std::string::npos) << note;
  EXPECT_EQ(note.find('\n'), std::string::npos);
  // A small move that routes as it is says nothing.
  LayerTransform nudged = home.stations[1];
  nudged.translate[0] += 0.02;
  EXPECT_EQ(station_placed(r, home, 1, nudged, &note).stations[1], nudged);
  EXPECT_EQ(note, "");
}
