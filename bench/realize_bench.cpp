// Figures for the realization issue (issue 10's speed table): on the cover of a 40k-face
// torus with a +- pair at N = 4 (about 160k cover faces), the Laplacian layer connection's
// factorisation and its re-solve after a layer transform changed, the deformation's
// factorisation and one re-solve after a handle moved; and the self-intersection count of a
// 200k-triangle realization (the Laplacian-connected cover of a 50k-face torus at N = 4) and
// of a 200k-face torus (no pair to test: the tree and the adjacency filter alone).
// bench/timings/pipeline_timings.cpp prints the same figures natively and in wasm.
#include <benchmark/benchmark.h>

#include <map>
#include <memory>

#include "core/mesh/primitives.h"
#include "core/realize/deformation.h"
#include "core/realize/laplacian_connection.h"
#include "core/realize/self_intersections.h"
#include "core/scene/scene.h"

using namespace bcs;

namespace {

const Scene& torus_scene(int faces) {
  static std::map<int, std::unique_ptr<Scene>> scenes;
  auto& s = scenes[faces];
  if (!s) {
    SceneParams p;
    p.mesh = {MeshSourceKind::primitive, "torus", faces, nullptr};
    p.N = 4;
    p.singularities = {{10, 1}, {faces / 4 + 13, -1}};
    s = std::make_unique<Scene>(p);
  }
  return *s;
}

LayerPlacement turned_placement(const SurfaceMesh& base, double degrees) {
  return layer_placement(base, 4, {{}, {{0, 0, 0}, {0, 0, degrees}, 1}});
}

void BM_ConnectionFactorise(benchmark::State& state) {
  const VerifiedCover& c = torus_scene(40000).cover();
  int smoothed = 0;
  for (auto _ : state) {
    LaplacianConnection lc(c.cover, c.safe.mesh, kDefaultConnectionThreshold);
    smoothed = lc.num_smoothed();
    benchmark::DoNotOptimize(lc);
  }
  state.counters["cover_faces"] = c.cover.mesh.num_faces();
  state.counters["smoothed_vertices"] = smoothed;
}
BENCHMARK(BM_ConnectionFactorise)->Unit(benchmark::kMillisecond)->MinTime(2.0);

void BM_ConnectionResolve(benchmark::State& state) {
  const VerifiedCover& c = torus_scene(40000).cover();
  const LaplacianConnection lc(c.cover, c.safe.mesh, kDefaultConnectionThreshold);
  double degrees = 0;
  for (auto _ : state) {
    degrees += 1;  // a new layer transform each time: new boundary values, same factorisation
    benchmark::DoNotOptimize(lc.realize(turned_placement(c.safe.mesh, degrees)));
  }
  state.counters["cover_faces"] = c.cover.mesh.num_faces();
}
BENCHMARK(BM_ConnectionResolve)->Unit(benchmark::kMillisecond)->MinTime(2.0);

void BM_DeformationFactorise(benchmark::State& state) {
  const VerifiedCover& c = torus_scene(40000).cover();
  const std::vector<Vec3> rest = laplacian_realization(c.cover, c.safe.mesh, turned_placement(c.safe.mesh, 0)).positions;
  const auto handles = default_deformation_handles(c.cover, c.safe.mesh);
  for (auto _ : state) benchmark::DoNotOptimize(Deformation(c.cover, c.safe.mesh, rest, handles));
  state.counters["cover_faces"] = c.cover.mesh.num_faces();
}
BENCHMARK(BM_DeformationFactorise)->Unit(benchmark::kMillisecond)->MinTime(2.0);

void BM_DeformationResolve(benchmark::State& state) {
  const VerifiedCover& c = torus_scene(40000).cover();
  const std::vector<Vec3> rest = laplacian_realization(c.cover, c.safe.mesh, turned_placement(c.safe.mesh, 0)).positions;
  const Deformation d(c.cover, c.safe.mesh, rest, default_deformation_handles(c.cover, c.safe.mesh));
  std::vector<HandleMotion> motion(d.num_handles());
  for (auto _ : state) {
    motion[1].translate[0] += 0.01;  // the handle dragged a little further each time
    motion[1].rotate_deg[2] += 1;
    benchmark::DoNotOptimize(d.deform(motion));
  }
  state.counters["cover_faces"] = c.cover.mesh.num_faces();
}
BENCHMARK(BM_DeformationResolve)->Unit(benchmark::kMillisecond)->MinTime(2.0);

void BM_SelfIntersectionsRealization(benchmark::State& state) {
  const VerifiedCover& c = torus_scene(50000).cover();
  const std::vector<Vec3> p = laplacian_realization(c.cover, c.safe.mesh, turned_placement(c.safe.mesh, 0)).positions;
  long long count = 0;
  for (auto _ : state) count = count_self_intersections(p, c.cover.mesh.triangles());
  state.counters["triangles"] = c.cover.mesh.num_faces();
  state.counters["intersecting_pairs"] = static_cast<double>(count);
}
BENCHMARK(BM_SelfIntersectionsRealization)->Unit(benchmark::kMillisecond)->MinTime(2.0);

void BM_SelfIntersectionsTorus(benchmark::State& state) {
  const SurfaceMesh m = SurfaceMesh::from_soup(make_primitive("torus", 200000));
  for (auto _ : state) benchmark::DoNotOptimize(count_self_intersections(m));
  state.counters["triangles"] = m.num_faces();
}
BENCHMARK(BM_SelfIntersectionsTorus)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace

BENCHMARK_MAIN();
