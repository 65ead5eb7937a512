// Figures for the animation part of issue 10's speed table: on the 2-fold cover of a
// 10k-face torus with a +- pair (20k cover faces), one inflation frame (positions(t) into a
// kept buffer; goal <= 8 ms), the preparation (regions, charts and the ring's factorisation,
// then the first placement), and a retarget (a new spin: one back-substitution), for a
// ramification point with the automatic sizes and with a ring over most of the cover, and
// for a handle loop; and the cover's handle loops by tree-cotree.
// bench/timings/pipeline_timings.cpp prints the same figures natively and in wasm.
#include <benchmark/benchmark.h>

#include <memory>

#include "core/animate/handle_inflation.h"
#include "core/animate/handle_loops.h"
#include "core/animate/ramification_inflation.h"
#include "core/scene/scene.h"

using namespace bcs;

namespace {

const Scene& torus_scene() {
  static std::unique_ptr<Scene> s;
  if (!s) {
    SceneParams p;  // a primitive by default
    p.mesh.name = "torus";
    p.mesh.faces = 10000;
    p.N = 2;
    p.singularities = {{10, 1}, {10000 / 4 + 13, -1}};
    s = std::make_unique<Scene>(p);
  }
  return *s;
}

const std::vector<std::vector<int>>& loops() {
  static const std::vector<std::vector<int>> l = cover_handle_loops(torus_scene().cover().cover, torus_scene().cover().safe.mesh);
  return l;
}

InflationParams ramification_params() {
  InflationParams p;
  p.kind = InflationKind::ramification;
  p.ramification.vertex = ramification_points(torus_scene().cover().cover)[0];
  return p;
}

// The same point with a ring reaching most of the cover: the largest back-substitution.
InflationParams wide_ramification_params() {
  InflationParams p = ramification_params();
  p.ramification.transition = 1.5;
  return p;
}

InflationParams handle_params() {
  InflationParams p;
  p.kind = InflationKind::handle;
  p.handle.loop = 0;
  return p;
}

std::unique_ptr<Inflation> make(const InflationParams& p) {
  const VerifiedCover& c = torus_scene().cover();
  return make_inflation(c.cover, c.safe.mesh, c.cover.mesh.positions(), p, loops());
}

void counters(benchmark::State& state, const Inflation& inf) {
  int region = 0;
  for (MorphPart m : inf.vertex_parts()) region += m == MorphPart::region;
  state.counters["cover_faces"] = torus_scene().cover().cover.mesh.num_faces();
  state.counters["region_vertices"] = region;
  state.counters["ring_vertices"] = inf.num_transition();
}

void BM_Prepare(benchmark::State& state, InflationParams (*params)()) {
  std::unique_ptr<Inflation> inf;
  for (auto _ : state) inf = make(params());
  counters(state, *inf);
}
BENCHMARK_CAPTURE(BM_Prepare, ramification, ramification_params)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK_CAPTURE(BM_Prepare, handle, handle_params)->Unit(benchmark::kMillisecond)->MinTime(1.0);

void BM_Frame(benchmark::State& state, InflationParams (*params)()) {
  const std::unique_ptr<Inflation> inf = make(params());
  std::vector<Vec3> x;
  int frame = 0;
  for (auto _ : state) {
    inf->positions((frame++ % 101) / 100.0, x);  // t from 0 to 1 and again
    benchmark::DoNotOptimize(x.data());
  }
  counters(state, *inf);
}
BENCHMARK_CAPTURE(BM_Frame, ramification, ramification_params)->Unit(benchmark::kMicrosecond)->MinTime(1.0);
BENCHMARK_CAPTURE(BM_Frame, handle, handle_params)->Unit(benchmark::kMicrosecond)->MinTime(1.0);

void BM_Retarget(benchmark::State& state, InflationParams (*params)()) {
  const std::unique_ptr<Inflation> inf = make(params());
  InflationParams p = inf->resolved();
  for (auto _ : state) {
    p.ramification.spin_deg += 1;  // a new target each time: new boundary values, same factorisation
    p.handle.spin_deg += 1;
    benchmark::DoNotOptimize(inf->retarget(p));
  }
  counters(state, *inf);
}
BENCHMARK_CAPTURE(BM_Retarget, ramification, ramification_params)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK_CAPTURE(BM_Retarget, handle, handle_params)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK_CAPTURE(BM_Prepare, ramification_wide_ring, wide_ramification_params)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK_CAPTURE(BM_Frame, ramification_wide_ring, wide_ramification_params)->Unit(benchmark::kMicrosecond)->MinTime(1.0);
BENCHMARK_CAPTURE(BM_Retarget, ramification_wide_ring, wide_ramification_params)->Unit(benchmark::kMillisecond)->MinTime(1.0);

void BM_HandleLoops(benchmark::State& state) {
  const VerifiedCover& c = torus_scene().cover();
  for (auto _ : state) benchmark::DoNotOptimize(cover_handle_loops(c.cover, c.safe.mesh));
  state.counters["cover_faces"] = c.cover.mesh.num_faces();
}
BENCHMARK(BM_HandleLoops)->Unit(benchmark::kMillisecond)->MinTime(1.0);

}  // namespace

BENCHMARK_MAIN();
