// Figure for the cover issue: an N = 4 cover of a ~40k-face mesh rebuilt after moving one
// singularity (field re-solve by back-substitution + indices + safe splits and their matching
// + cut graph + stitching + connectivity), goal <= 33 ms native; verification of the rebuilt
// cover apart.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <memory>

#include "core/cover/verified_cover.h"
#include "core/cover/verify_cover.h"
#include "core/field/prescribed_field.h"
#include "core/field/singularities.h"
#include "core/field/transport.h"
#include "core/mesh/homology.h"
#include "core/mesh/primitives.h"

using namespace bcs;

namespace {

struct Scene {
  SurfaceMesh mesh;
  std::unique_ptr<PrescribedFieldSolver> solver;
  std::vector<Singularity> singularities;
};

Scene& scene() {
  static Scene s = [] {
    Scene x;
    x.mesh = SurfaceMesh::from_soup(make_torus(40000));
    x.solver = std::make_unique<PrescribedFieldSolver>(x.mesh, homology_generators(x.mesh).dual_loops);
    // chi = 0: six +1/4 and six -1/4, spread over the vertex ids.
    const int nv = x.mesh.num_vertices();
    for (int i = 0; i < 12; ++i) x.singularities.push_back({(i * 7919 + 13) % nv, i < 6 ? -1 : 1});
    std::printf("base: %d faces, %d vertices; N = 4 cover: %d triangles\n", x.mesh.num_faces(), nv, 4 * x.mesh.num_faces());
    return x;
  }();
  return s;
}

// The cover steps the app runs after the edit (core/cover/verified_cover.h), up to the
// verification, which is timed apart.
VerifiedCover rebuild(const Scene& s, const std::vector<Singularity>& sing) {
  const RosyField field = s.solver->solve(4, sing).field;
  const EdgeMatching mt = principal_matching(s.mesh, s.solver->transport(), field);
  CoverBuild b;
  cover_safe_base_step(b, s.mesh, field, vertex_index_k(s.mesh, mt, s.solver->angle_defects()),
                       kDefaultCoverMemoryLimitMB);
  cover_stitch_step(b, -1, {});
  return std::move(b.result);
}

void BM_MoveOneSingularityAndRebuild(benchmark::State& state) {
  Scene& s = scene();
  int step = 0, faces = 0;
  for (auto _ : state) {
    std::vector<Singularity> sing = s.singularities;
    // Move the first singularity to a neighbour (alternating back and forth).
    const int v = sing[0].vertex;
    sing[0].vertex = s.mesh.head(s.mesh.vertex_halfedge(v));
    if (++step % 2 == 0) sing[0].vertex = v;
    const VerifiedCover built = rebuild(s, sing);
    faces = built.cover.mesh.num_faces();
  }
  state.counters["cover_faces"] = faces;
}
BENCHMARK(BM_MoveOneSingularityAndRebuild)->Unit(benchmark::kMillisecond)->MinTime(2.0);

void BM_VerifyRebuiltCover(benchmark::State& state) {
  Scene& s = scene();
  const VerifiedCover built = rebuild(s, s.singularities);
  int genus = -1;
  for (auto _ : state) genus = verify_cover(built.safe.mesh, built.safe.field, built.cover).genus.value_or(-1);
  state.counters["genus"] = genus;
}
BENCHMARK(BM_VerifyRebuiltCover)->Unit(benchmark::kMillisecond)->MinTime(1.0);

}  // namespace

BENCHMARK_MAIN();
