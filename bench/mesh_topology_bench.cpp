// Figures for the mesh layer beyond loading: validating a soup, building the halfedge mesh
// through the closed-manifold gate, and the tree-cotree homology generators, on a genus-8
// primitive at about 1M and 70k triangles; and making the primitive itself.
#include <benchmark/benchmark.h>

#include "core/mesh/homology.h"
#include "core/mesh/primitives.h"
#include "core/mesh/repair/require_closed_manifold.h"
#include "core/mesh/repair/validate.h"

namespace {

const bcs::TriangleSoup& genus8(int faces) {
  static const bcs::TriangleSoup big = bcs::make_genus_surface(8, 1'000'000);
  static const bcs::TriangleSoup small = bcs::make_genus_surface(8, 70'000);
  return faces > 100'000 ? big : small;
}

void BM_Validate(benchmark::State& state) {
  const auto& s = genus8(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(bcs::validate(s));
  state.counters["faces"] = static_cast<double>(s.triangles.size());
}

void BM_RequireClosedManifold(benchmark::State& state) {
  const auto& s = genus8(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(bcs::require_closed_manifold(s));
  state.counters["faces"] = static_cast<double>(s.triangles.size());
}

void BM_HomologyGenerators(benchmark::State& state) {
  const bcs::SurfaceMesh m = bcs::SurfaceMesh::from_soup(genus8(static_cast<int>(state.range(0))));
  for (auto _ : state) benchmark::DoNotOptimize(bcs::homology_generators(m));
  state.counters["faces"] = m.num_faces();
}

void BM_MakeGenus8(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(bcs::make_genus_surface(8, static_cast<int>(state.range(0))));
}

}  // namespace

BENCHMARK(BM_Validate)->Arg(70'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RequireClosedManifold)->Arg(70'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_HomologyGenerators)->Arg(70'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MakeGenus8)->Arg(70'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
