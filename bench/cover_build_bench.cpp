// Figures for the cover issue: 100-fold covers of the 11092-face double torus
// (tests/data/genus2_eight.off). Construction (cut graph, stitching, cover connectivity; field
// given), verification and file output are timed separately; peak heap bytes per cover
// triangle are counted by this program's own operator new.
//  - "given": 426 singularities (113 x +1/100, 313 x -1/100) solved on the mesh as it is. At
//    N = 100 this mesh is too coarse for them, so principal matching reads the field back
//    with more singularities (printed); it is still a valid field and the cover is verified.
//    This is the goal's scale: 1,109,200 cover triangles.
//  - "paper": the same request designed with refinement (the field reads back exactly), then
//    made safe: the paper's case with 21188 handles, on the refined base (printed).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <new>
#include <numeric>
#include <random>

#include "core/common/stopwatch.h"
#include "core/cover/branched_cover.h"
#include "core/cover/cut_graph.h"
#include "core/cover/safe_base.h"
#include "core/cover/verify_cover.h"
#include "core/field/designed_field.h"
#include "core/field/singularities.h"
#include "core/field/transport.h"
#include "core/mesh/geometry.h"
#include "core/mesh/io/mesh_io.h"
#include "core/mesh/repair/require_closed_manifold.h"

namespace {
std::atomic<long long> g_current{0}, g_peak{0};
void note_alloc(long long n) {
  const long long now = g_current += n;
  long long p = g_peak.load();
  while (now > p && !g_peak.compare_exchange_weak(p, now)) {
  }
}
}  // namespace

void* operator new(std::size_t n) {
  void* p = std::malloc(n + 16);
  if (!p) throw std::bad_alloc();
  *static_cast<std::size_t*>(p) = n;
  note_alloc(static_cast<long long>(n));
  return static_cast<char*>(p) + 16;
}
void operator delete(void* p) noexcept {
  if (!p) return;
  char* base = static_cast<char*>(p) - 16;
  g_current -= static_cast<long long>(*reinterpret_cast<std::size_t*>(base));
  std::free(base);
}
void operator delete(void* p, std::size_t) noexcept { operator delete(p); }

using namespace bcs;

namespace {

// Index numerators of a field as principal matching reads it.
std::vector<int> indices_of(const SurfaceMesh& m, const RosyField& f) {
  return vertex_index_k(m, principal_matching(m, edge_transport(m, face_frames(m)), f), angle_defects(m));
}

struct Case {
  std::string name;
  SurfaceMesh base;
  RosyField field;
  EdgeMatching matching;
  std::vector<int> k;
  int singularities = 0;
};

// 113 singularities of +1/100 and 313 of -1/100 (sum -200 = N chi) at random vertices.
std::vector<Singularity> request(const SurfaceMesh& m) {
  std::vector<int> verts(m.num_vertices());
  std::iota(verts.begin(), verts.end(), 0);
  std::shuffle(verts.begin(), verts.end(), std::mt19937(2024));
  std::vector<Singularity> req;
  for (int i = 0; i < 426; ++i) req.push_back({verts[i], i < 113 ? 1 : -1});
  return req;
}

Case make_case(bool paper) {
  const SurfaceMesh m = require_closed_manifold(read_mesh(std::string(BCS_TEST_DATA_DIR) + "/genus2_eight.off"));
  const auto gens = homology_generators(m).dual_loops;
  PrescribedFieldSolver solver(m, gens);
  Case out;
  out.name = paper ? "paper" : "given";
  int added = 0;
  if (paper) {
    const DesignedField d = design_field(m, gens, solver, 100, request(m), {});
    SafeBase safe = split_singular_edges(d.mesh, d.field, indices_of(d.mesh, d.field));
    out.base = std::move(safe.mesh);
    out.field = std::move(safe.field);
    added = d.faces_added + safe.faces_added;
  } else {
    out.base = m;
    out.field = solver.solve(100, request(m)).field;
  }
  out.matching = principal_matching(out.base, edge_transport(out.base, face_frames(out.base)), out.field);
  out.k = vertex_index_k(out.base, out.matching, angle_defects(out.base));
  out.singularities = static_cast<int>(singularities(out.k).size());
  std::printf("case %s: base %d faces (%d added by refinement), %d singularities read back, N = 100, %d cover triangles\n",
              out.name.c_str(), out.base.num_faces(), added, out.singularities, 100 * out.base.num_faces());
  return out;
}

const Case& given_case() {
  static const Case c = make_case(false);
  return c;
}
const Case& paper_case() {
  static const Case c = make_case(true);
  return c;
}
const Case& pick(const benchmark::State& state) { return state.range(0) == 0 ? given_case() : paper_case(); }

void BM_Construction(benchmark::State& state) {
  const Case& c = pick(state);
  long long peak_extra = 0, faces = 0;
  for (auto _ : state) {
    const long long before = g_current.load();
    g_peak = before;
    const CutGraph cut = grow_cut_graph(c.base, c.matching, c.k);
    BranchedCover cover = build_cover(c.base, cut, c.k);
    peak_extra = g_peak.load() - before;
    faces = cover.mesh.num_faces();
    benchmark::DoNotOptimize(cover.mesh.num_vertices());
  }
  state.counters["cover_faces"] = static_cast<double>(faces);
  state.counters["peak_bytes_per_tri"] = static_cast<double>(peak_extra) / faces;
}
BENCHMARK(BM_Construction)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->MinTime(2.0);

void BM_ConstructionStages(benchmark::State& state) {
  const Case& c = pick(state);
  double t_cut = 0, t_build = 0;
  for (auto _ : state) {
    auto t0 = std::chrono::steady_clock::now();
    const CutGraph cut = grow_cut_graph(c.base, c.matching, c.k);
    t_cut += ms_since(t0);
    t0 = std::chrono::steady_clock::now();
    BranchedCover cover = build_cover(c.base, cut, c.k);
    t_build += ms_since(t0);
    benchmark::DoNotOptimize(cover.mesh.num_vertices());
  }
  state.counters["cut_graph_ms"] = t_cut / state.iterations();
  state.counters["stitch_and_connectivity_ms"] = t_build / state.iterations();
}
BENCHMARK(BM_ConstructionStages)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->MinTime(2.0);

// How much of the construction is SurfaceMesh::from_gluing (twin validation, edges, vertex
// halfedges) on the finished arrays, i.e. not the cover's own work.
void BM_HalfedgeConnectivityShare(benchmark::State& state) {
  const Case& c = pick(state);
  const BranchedCover cover = build_cover(c.base, grow_cut_graph(c.base, c.matching, c.k), c.k);
  for (auto _ : state) {
    state.PauseTiming();
    auto p = cover.mesh.positions();
    auto t = cover.mesh.triangles();
    auto w = cover.mesh.twins();
    state.ResumeTiming();
    SurfaceMesh m = SurfaceMesh::from_gluing(std::move(p), std::move(t), std::move(w));
    benchmark::DoNotOptimize(m.num_edges());
  }
}
BENCHMARK(BM_HalfedgeConnectivityShare)->Arg(0)->Unit(benchmark::kMillisecond)->MinTime(2.0);

void BM_Verification(benchmark::State& state) {
  const Case& c = pick(state);
  const BranchedCover cover = build_cover(c.base, grow_cut_graph(c.base, c.matching, c.k), c.k);
  int handles = 0, components = 0, handles_formula = -1;
  long long peak_extra = 0;
  for (auto _ : state) {
    const long long before = g_current.load();
    g_peak = before;
    const CoverReport r = verify_cover(c.base, c.field, cover);
    peak_extra = g_peak.load() - before;
    handles = r.handles;
    components = r.components;
    handles_formula = r.handles_formula.value_or(-1);
  }
  state.counters["handles"] = handles;
  state.counters["components"] = components;
  state.counters["handles_formula"] = handles_formula;
  state.counters["verify_peak_bytes_per_tri"] = static_cast<double>(peak_extra) / cover.mesh.num_faces();
}
BENCHMARK(BM_Verification)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->MinTime(1.0);

void BM_WriteObjAndPly(benchmark::State& state) {
  const Case& c = pick(state);
  const BranchedCover cover = build_cover(c.base, grow_cut_graph(c.base, c.matching, c.k), c.k);
  const TriangleSoup soup = cover.mesh.to_soup();
  double t_obj = 0, t_ply = 0;
  for (auto _ : state) {
    auto t0 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(obj_string(soup).size());
    t_obj += ms_since(t0);
    t0 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(ply_binary_bytes(soup).size());
    t_ply += ms_since(t0);
  }
  state.counters["obj_text_ms"] = t_obj / state.iterations();
  state.counters["ply_binary_ms"] = t_ply / state.iterations();
}
BENCHMARK(BM_WriteObjAndPly)->Arg(0)->Unit(benchmark::kMillisecond)->MinTime(1.0);

}  // namespace

BENCHMARK_MAIN();
