// Figures for the field issue: smoothest field, prescribed first solve (factorisation
// included) and re-solve after moving one singularity, on ~40k-face meshes.
#include <benchmark/benchmark.h>

#include "core/field/designed_field.h"
#include "core/field/prescribed_field.h"
#include "core/field/singularity_edits.h"
#include "core/field/smoothest_field.h"
#include "core/field/transport.h"
#include "core/mesh/homology.h"
#include "core/mesh/primitives.h"

using namespace bcs;

namespace {

const SurfaceMesh& mesh40k() {
  static const SurfaceMesh m = SurfaceMesh::from_soup(make_primitive("genus2", 40000));
  return m;
}

std::vector<Singularity> pairs_for(const SurfaceMesh& m, int N) {
  // N chi = -2N for genus 2: 2N singularities of -1, plus two +- pairs.
  std::vector<Singularity> s;
  const int V = m.num_vertices();
  for (int i = 0; i < 2 * N; ++i) s.push_back({(i * 7919) % V, -1});
  s.push_back({V / 3, 1});
  s.push_back({V / 3 + 17, -1});
  return normalized(s);
}

void BM_SmoothestField(benchmark::State& state) {
  const SurfaceMesh& m = mesh40k();
  for (auto _ : state) {
    const FaceFrames fr = face_frames(m);
    benchmark::DoNotOptimize(smoothest_field(m, fr, edge_transport(m, fr), 4));
  }
  state.counters["faces"] = m.num_faces();
}

void BM_PrescribedFirstSolve(benchmark::State& state) {
  const SurfaceMesh& m = mesh40k();
  const auto loops = homology_generators(m).dual_loops;
  const auto sing = pairs_for(m, 4);
  for (auto _ : state) {
    PrescribedFieldSolver solver(m, loops);
    benchmark::DoNotOptimize(solver.solve(4, sing));
  }
  state.counters["faces"] = m.num_faces();
}

void BM_PrescribedResolveAfterMove(benchmark::State& state) {
  const SurfaceMesh& m = mesh40k();
  const auto loops = homology_generators(m).dual_loops;
  PrescribedFieldSolver solver(m, loops);
  auto sing = pairs_for(m, 4);
  int step = 0;
  for (auto _ : state) {
    const int from = sing.back().vertex;
    const int to = m.head(m.vertex_halfedge(from));  // drag to a neighbour
    sing = move_singularity(sing, from, to);
    benchmark::DoNotOptimize(solver.solve(4, sing));
    ++step;
  }
  state.counters["faces"] = m.num_faces();
}

void BM_DesignFieldResolveAfterMove(benchmark::State& state) {
  // The whole interactive step: re-solve + integrate + re-measure (read-back check).
  const SurfaceMesh& m = mesh40k();
  const auto loops = homology_generators(m).dual_loops;
  PrescribedFieldSolver solver(m, loops);
  auto sing = pairs_for(m, 4);
  for (auto _ : state) {
    const int from = sing.back().vertex;
    sing = move_singularity(sing, from, m.head(m.vertex_halfedge(from)));
    benchmark::DoNotOptimize(design_field(m, loops, solver, 4, sing, {}));
  }
}

}  // namespace

BENCHMARK(BM_SmoothestField)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_PrescribedFirstSolve)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_PrescribedResolveAfterMove)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DesignFieldResolveAfterMove)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
