// Figures for the realization issue's tube rows: the first build of the tube realization of
// each preset (goal for the largest, sphere-10: <= 200 ms), that build in its parts, and the
// edits a user makes (moving a station: goal <= 16 ms, one its tubes follow as they are and
// one the router must route; dragging a layer; a stroke).
// The field each preset starts from is a scene's earlier stage and is timed apart.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <string>

#include "core/realize/realization_presets.h"
#include "core/realize/self_intersections.h"
#include "core/realize/tube_realization.h"

using namespace bcs;

namespace {

const PresetField& field_of(const std::string& name) {
  static std::map<std::string, PresetField> cache;
  auto it = cache.find(name);
  if (it == cache.end()) it = cache.emplace(name, preset_field(realization_preset(name))).first;
  return it->second;
}

TubeOptions options_of(const PresetField& f) {
  TubeOptions o;
  o.groups = f.groups;
  return o;
}

TubeRealization& largest() {
  static TubeRealization r = [] {
    const PresetField& f = field_of("sphere-10");
    TubeRealization x = realize_tubes(f.mesh, f.field, f.k, options_of(f));
    std::printf("sphere-10: field mesh %d faces; refined base %d faces; cover %d triangles; %d stations; %lld crossings\n",
                f.mesh.num_faces(), x.base.verified.safe.mesh.num_faces(), x.cover_mesh().num_faces(), x.components(),
                x.self_intersections);
    return x;
  }();
  return r;
}

void BM_PresetField(benchmark::State& state, std::string name) {
  const RealizationPreset& p = realization_preset(name);
  for (auto _ : state) benchmark::DoNotOptimize(preset_field(p));
}

void BM_FirstBuild(benchmark::State& state, std::string name) {
  const PresetField& f = field_of(name);
  const TubeOptions o = options_of(f);
  int triangles = 0;
  for (auto _ : state) {
    const TubeRealization r = realize_tubes(f.mesh, f.field, f.k, o);
    triangles = r.cover_mesh().num_faces();
  }
  state.counters["cover_triangles"] = triangles;
}

// The first build in its parts (on the largest preset).
void BM_PartBase(benchmark::State& state) {
  const PresetField& f = field_of("sphere-10");
  const TubeOptions o = options_of(f);
  for (auto _ : state) benchmark::DoNotOptimize(build_tube_base(f.mesh, f.field, f.k, o));
}

void BM_PartStationsAndTubes(benchmark::State& state) {
  const TubeRealization& r = largest();
  for (auto _ : state)
    for (const TubeComponent& c : r.base.regions.components) {
      benchmark::DoNotOptimize(docking_station(r.base.verified.cover, r.base.verified.safe.mesh, c));
      benchmark::DoNotOptimize(tube_geometry(r.base.verified.cover, r.base.verified.safe.mesh, c, r.base.tube_s, r.base.tube_theta));
    }
}

void BM_PartPlaceEverything(benchmark::State& state) {
  TubeRealization& r = largest();
  const TubeLayout layout = r.layout;
  for (auto _ : state) set_tube_layout(r, layout);
}

void BM_PartCountCrossings(benchmark::State& state) {
  const TubeRealization& r = largest();
  for (auto _ : state) benchmark::DoNotOptimize(count_self_intersections(r.realization.positions, r.cover_mesh().triangles()));
}

void BM_MoveStation(benchmark::State& state) {
  TubeRealization& r = largest();
  const LayerTransform home = r.layout.stations[2];
  const Vec3 at(home.translate[0], home.translate[1], home.translate[2]);
  int step = 0;
  for (auto _ : state) move_station(r, 2, at + Vec3(0.1 * (++step % 2), 0, 0.05));
  set_station_placement(r, 2, home);
}

// A move the router must work for (issue 10's case): station 1 of torus-2-two-pairs 30% of the
// way towards the middle of tube (0, 0), where its tube from layer 0 cannot follow, so the
// station stops short (halving the way 6 times), and back home.
void BM_MoveStationRouted(benchmark::State& state) {
  const PresetField& f = field_of("torus-2-two-pairs");
  TubeRealization r = realize_tubes(f.mesh, f.field, f.k, options_of(f));
  const TubeGeometry& g = r.tubes[0];
  Vec3 middle = Vec3::Zero();
  int n = 0;
  for (size_t v = 0; v < g.chart.s.size(); ++v)
    if (std::abs(g.chart.s[v] - 0.5) < 0.05) middle += r.realization.positions[g.lift[0][v]], ++n;
  middle /= n;
  const TubeLayout home = r.layout;
  const Vec3 at(home.stations[1].translate[0], home.stations[1].translate[1], home.stations[1].translate[2]);
  for (auto _ : state) {
    move_station(r, 1, at + 0.3 * (middle - at));
    set_tube_layout(r, home);
  }
}

void BM_DragLayer(benchmark::State& state) {
  TubeRealization& r = largest();
  const LayerTransform home = r.layout.layers[1];
  int step = 0;
  for (auto _ : state) {
    LayerTransform t = home;
    t.translate[2] += 0.1 * (++step % 2);
    set_layer_placement(r, 1, t);
  }
  set_layer_placement(r, 1, home);
}

void BM_RerouteByStroke(benchmark::State& state) {
  TubeRealization& r = largest();
  const TubeEnds ends = tube_ends(r.tubes[0], 0, r.realization.positions);
  std::vector<Vec3> stroke;
  for (int i = 0; i <= 60; ++i) {
    const double t = i / 60.0;
    stroke.push_back((1 - t) * ends.start + t * ends.end + 4 * t * (1 - t) * Vec3(0, 0, 0.4));
  }
  const TubePath home = r.layout.tubes[0];
  for (auto _ : state) reroute_tube(r, 0, 0, stroke);
  set_tube_path(r, 0, 0, home);
}

const bool registered = [] {
  benchmark::RegisterBenchmark("PresetField/sphere-10", BM_PresetField, std::string("sphere-10"))->Unit(benchmark::kMillisecond);
  for (const RealizationPreset& p : realization_presets())
    benchmark::RegisterBenchmark(("FirstBuild/" + p.name).c_str(), BM_FirstBuild, p.name)
        ->Unit(benchmark::kMillisecond)
        ->Iterations(5);
  benchmark::RegisterBenchmark("Part/sphere-10/base_refined_cover_verified", BM_PartBase)->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("Part/sphere-10/stations_and_tube_charts", BM_PartStationsAndTubes)->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("Part/sphere-10/place_everything", BM_PartPlaceEverything)->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("Part/sphere-10/count_crossings", BM_PartCountCrossings)->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("Edit/sphere-10/move_station", BM_MoveStation)->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("Edit/torus-2-two-pairs/move_station_routed", BM_MoveStationRouted)->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("Edit/sphere-10/drag_layer", BM_DragLayer)->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("Edit/sphere-10/reroute_by_stroke", BM_RerouteByStroke)->Unit(benchmark::kMillisecond);
  return true;
}();

}  // namespace

BENCHMARK_MAIN();
