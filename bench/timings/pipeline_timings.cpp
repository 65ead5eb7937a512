// Times the interactive steps of the pipeline, natively or in wasm (same source): smoothest
// field, prescribed first solve (factorisation included), re-solve after moving one
// singularity, and the scene's whole "move a singularity" edit (field + verified cover);
// then the realizations (issue 10): Laplacian layer connection and deformation on the cover
// of a 40k-face torus at N = 4 (factorisation, re-solve), and the self-intersection count of
// a 200k-triangle realization; then the same through the scene (the realization stage's
// position-only edits, the tube realization's first build, measuring it); the inflation
// animations (issue 10, section 7) on the 2-fold cover of a 10k-face torus (20k cover
// faces): preparation, frames, a retarget; the 100-fold cover of tests/data/genus2_eight.off
// for the smoothest 100-RoSy field (about 1.1M triangles, the case `bcs cover genus2_eight.off
// --n 100 --smoothest` builds): construction and verification with warm memory.
// Each figure is the median of several runs after a warm-up run (V8 optimises late).
// Usage: pipeline_timings [--quick] [--table]  (--table: only the rows of issue 14's table,
// which scripts/bench_table.mjs prints side by side with the wasm figures)
#include <algorithm>
#include <chrono>
#include <ctime>
#include <cstdio>
#include <cstring>
#include <functional>
#include <memory>
#include <string>
#include <vector>
#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include "core/animate/handle_inflation.h"
#include "core/animate/handle_loops.h"
#include "core/animate/ramification_inflation.h"
#include "core/field/designed_field.h"
#include "core/field/singularities.h"
#include "core/field/singularity_edits.h"
#include "core/field/smoothest_field.h"
#include "core/field/transport.h"
#include "core/mesh/geometry.h"
#include "core/mesh/homology.h"
#include "core/mesh/io/mesh_io.h"
#include "core/mesh/repair/require_closed_manifold.h"
#include "core/mesh/primitives.h"
#include "core/realize/deformation.h"
#include "core/realize/laplacian_connection.h"
#include "core/realize/self_intersections.h"
#include "core/scene/preset_scene.h"
#include "core/scene/scene.h"

using namespace bcs;

namespace {

// Median wall time, and the median process CPU time (a fairer figure on a loaded machine).
double last_cpu_ms = 0;
// Median of `f` alone, `setup` run untimed before each run (and before the warm-up).
double median_ms_after(int runs, const std::function<void()>& setup, const std::function<void()>& f) {
  std::vector<double> t, c;
  for (int i = 0; i <= runs; ++i) {
    setup();
    const auto a = std::chrono::steady_clock::now();
    const std::clock_t ca = std::clock();
    f();
    if (i == 0) continue;  // warm-up
    c.push_back(1000.0 * static_cast<double>(std::clock() - ca) / CLOCKS_PER_SEC);
    t.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - a).count());
  }
  std::sort(t.begin(), t.end());
  std::sort(c.begin(), c.end());
  last_cpu_ms = c[c.size() / 2];
  return t[t.size() / 2];
}

double median_ms(int runs, const std::function<void()>& f) {
  return median_ms_after(runs, [] {}, f);
}

void report(const char* what, int faces, double ms) {
  std::printf("%-52s faces %7d  %9.2f ms wall  %9.2f ms cpu\n", what, faces, ms, last_cpu_ms);
}

Scene torus_scene(int faces, int N) {
  SceneParams p;
  p.mesh = {MeshSourceKind::primitive, "torus", faces, nullptr};
  p.N = N;
  p.singularities = {{10, 1}, {faces / 4 + 13, -1}};
  return Scene(p);
}

void realization_timings(int runs) {
  const Scene scene = torus_scene(40000, 4);
  const VerifiedCover& c = scene.cover();
  const int F = c.cover.mesh.num_faces();
  const auto placement = [&](double degrees) { return layer_placement(c.safe.mesh, 4, {{}, {{0, 0, 0}, {0, 0, degrees}, 1}}); };
  report("Laplacian connection: factorisation (N=4 cover)", F,
         median_ms(runs, [&] { LaplacianConnection(c.cover, c.safe.mesh, kDefaultConnectionThreshold); }));
  const LaplacianConnection lc(c.cover, c.safe.mesh, kDefaultConnectionThreshold);
  std::printf("%-52s               %d of %d cover vertices smoothed, %zu essential edges\n", "", lc.num_smoothed(),
              c.cover.mesh.num_vertices(), essential_cut_graph_edges(c.cut).size());
  double degrees = 0;
  report("Laplacian connection: re-solve after a layer turned", F, median_ms(runs * 3, [&] { lc.realize(placement(degrees += 1)); }));
  const std::vector<Vec3> rest = lc.realize(placement(0)).positions;
  const auto handles = default_deformation_handles(c.cover, c.safe.mesh);
  report("deformation: factorisation (default handles)", F,
         median_ms(std::max(runs / 2, 1), [&] { Deformation(c.cover, c.safe.mesh, rest, handles); }));
  const Deformation d(c.cover, c.safe.mesh, rest, handles);
  std::vector<HandleMotion> motion(d.num_handles());
  report("deformation: re-solve after a handle moved", F, median_ms(runs * 3, [&] {
           motion[1].translate[0] += 0.01;
           motion[1].rotate_deg[2] += 1;
           d.deform(motion);
         }));
  const Scene big = torus_scene(50000, 4);
  const VerifiedCover& b = big.cover();
  const LaplacianConnection blc(b.cover, b.safe.mesh, kDefaultConnectionThreshold);
  const std::vector<Vec3> p = blc.realize(layer_placement(b.safe.mesh, 4, {})).positions;
  std::printf("%-52s               %d of %d cover vertices smoothed, %zu essential edges\n", "", blc.num_smoothed(),
              b.cover.mesh.num_vertices(), essential_cut_graph_edges(b.cut).size());
  long long pairs = 0;
  report("self-intersection count (Laplacian realization)", b.cover.mesh.num_faces(),
         median_ms(runs, [&] { pairs = count_self_intersections(p, b.cover.mesh.triangles()); }));
  std::printf("%-52s               %lld intersecting pairs\n", "", pairs);
}

// The realization stage through the scene: what a user's edit costs, from the edit call to
// the new positions (measuring is a job of its own, timed apart).
void scene_realization_timings(int runs) {
  Scene lap = torus_scene(40000, 4);
  lap.set_realization(RealizationMode::laplacian);
  const int F = lap.realization().cover->cover.mesh.num_faces();
  double degrees = 0;
  report("scene: layer transform, laplacian (a re-solve)", F, median_ms(runs * 3, [&] {
           lap.set_layer_transform(1, LayerTransform{{0, 0, 0}, {0, 0, degrees += 1}, 1});
         }));
  Scene tubes(preset_scene_params("sphere-10"));
  const int TF = tubes.realization().cover->cover.mesh.num_faces();
  report("scene: tubes, sphere-10: the realization stage, first build", TF,
         median_ms_after(std::max(runs / 2, 1), [&] { tubes.set_realization(RealizationMode::colocated); },
                         [&] { tubes.set_realization(RealizationMode::tubes); }));
  const LayerTransform at = tubes.realization().layout.stations[2];
  double dz = 0;
  report("scene: tubes, sphere-10: moving a station", TF, median_ms(runs * 3, [&] {
           tubes.move_station(2, Vec3(at.translate[0], at.translate[1], at.translate[2] + (dz += 0.001)));
         }));
  LayerTransform layer = tubes.realization().layout.layers[0];
  report("scene: tubes, sphere-10: dragging a layer", TF, median_ms(runs * 3, [&] {
           layer.translate[1] += 0.001;
           tubes.set_layer_transform(0, layer);
         }));
  report("scene: tubes, sphere-10: measuring (check, indices, count)", TF,
         median_ms_after(runs, [&] { tubes.move_station(2, Vec3(at.translate[0], at.translate[1], at.translate[2] + (dz += 0.001))); },
                         [&] { tubes.measure_realization(); }));
  std::printf("%-52s               %lld self-intersecting pairs, genus %d\n", "", *tubes.realization().self_intersections,
              tubes.realization().check->report.genus.value_or(-1));
}

// One inflation: its preparation, frames (positions(t) into a kept buffer) and a retarget.
void inflation_timing(const char* what, const VerifiedCover& c, const std::vector<std::vector<int>>& loops,
                      InflationParams p, int runs) {
  const int F = c.cover.mesh.num_faces();
  const std::vector<Vec3>& rest = c.cover.mesh.positions();
  report((std::string(what) + ": preparation").c_str(), F, median_ms(runs, [&] { make_inflation(c.cover, c.safe.mesh, rest, p, loops); }));
  const std::unique_ptr<Inflation> inf = make_inflation(c.cover, c.safe.mesh, rest, p, loops);
  std::vector<Vec3> x;
  int frame = 0;
  // A frame takes microseconds: time a thousand (t from 0 to 1 and again), one ms is a us each.
  report((std::string(what) + ": 1000 frames").c_str(), F, median_ms(runs, [&] {
           for (int i = 0; i < 1000; ++i) inf->positions((frame++ % 101) / 100.0, x);
         }));
  InflationParams q = inf->resolved();
  report((std::string(what) + ": retarget (new spin)").c_str(), F, median_ms(runs * 3, [&] {
           q.ramification.spin_deg += 1;
           q.handle.spin_deg += 1;
           inf->retarget(q);
         }));
  int region = 0;
  for (MorphPart m : inf->vertex_parts()) region += m == MorphPart::region;
  std::printf("%-52s               %d region and %d ring vertices\n", "", region, inf->num_transition());
}

void inflation_timings(int runs) {
  const Scene scene = torus_scene(10000, 2);
  const VerifiedCover& c = scene.cover();
  std::vector<std::vector<int>> loops;
  report("handle loops of the cover (tree-cotree)", c.cover.mesh.num_faces(),
         median_ms(runs, [&] { loops = cover_handle_loops(c.cover, c.safe.mesh); }));
  InflationParams p;
  p.kind = InflationKind::ramification;
  p.ramification.vertex = ramification_points(c.cover)[0];
  inflation_timing("ramification inflation", c, loops, p, runs);
  p.kind = InflationKind::handle;
  inflation_timing("handle inflation", c, loops, p, runs);
  // Through the scene: the edit of t as the page plays it (a frame and the stage around it).
  Scene animated = torus_scene(10000, 2);
  p.kind = InflationKind::ramification;
  animated.set_animation(p);
  int frame = 0;
  report("scene: ramification inflation, a new t", c.cover.mesh.num_faces(),
         median_ms(runs * 3, [&] { animated.set_animation_t((++frame % 101) / 100.0); }));
  InflationParams q = animated.params().animation;
  report("scene: ramification inflation, a new spin (retarget)", c.cover.mesh.num_faces(), median_ms(runs * 3, [&] {
           q.ramification.spin_deg += 1;
           animated.set_animation(q);
         }));
}

// The 100-fold cover of the double torus for its smoothest field: the construction (safe base,
// cut graph, stitching) and the verification, each the median over warm runs.
void large_cover_timings(int runs) {
  const SurfaceMesh m = require_closed_manifold(read_mesh(std::string(BCS_TEST_DATA_DIR) + "/genus2_eight.off"));
  const FaceFrames fr = face_frames(m);
  const auto tr = edge_transport(m, fr);
  const RosyField field = smoothest_field(m, fr, tr, 100);
  const std::vector<int> k = vertex_index_k(m, principal_matching(m, tr, field), angle_defects(m));
  std::vector<double> build, verify;
  int faces = 0;
  median_ms(runs, [&] {
    const VerifiedCover c = build_verified_cover(m, field, k);
    build.push_back(c.build_ms);  // as `bcs cover` reports "construction"
    verify.push_back(c.verify_ms);
    faces = c.cover.mesh.num_faces();
  });
  const auto median = [](std::vector<double> v) {
    v.erase(v.begin());  // the warm-up run
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  // The steps time themselves (wall clock): no cpu figure.
  std::printf("%-52s faces %7d  %9.2f ms wall\n", "100-fold cover of genus2_eight.off: construction", faces, median(build));
  std::printf("%-52s faces %7d  %9.2f ms wall\n", "100-fold cover of genus2_eight.off: verification", faces, median(verify));
  std::printf("%-52s               %.0f ns per cover triangle verified\n", "", 1e6 * median(verify) / faces);
}

}  // namespace

int main(int argc, char** argv) {
  // Natively, keep freed memory for the next run as the app's WebAssembly memory does (and as
  // `bcs` does: cli/main.cpp): else glibc hands each large block back to the kernel, and the
  // next run's page faults, on this virtual machine, cost more than a 1M-triangle cover build,
  // so the two columns of the table would not compare like with like.
#if defined(__GLIBC__)
  mallopt(M_MMAP_MAX, 0);
  mallopt(M_TRIM_THRESHOLD, -1);
#endif
  bool quick = false, table = false;
  for (int i = 1; i < argc; ++i) {
    quick = quick || std::strcmp(argv[i], "--quick") == 0;
    table = table || std::strcmp(argv[i], "--table") == 0;
  }
  const int runs = quick ? 3 : 7;
  const SurfaceMesh m = SurfaceMesh::from_soup(make_primitive("torus", 40000));
  const FaceFrames fr = face_frames(m);
  const auto tr = edge_transport(m, fr);
  report("smoothest 4-RoSy field", m.num_faces(), median_ms(runs, [&] { smoothest_field(m, fr, tr, 4); }));

  const auto loops = homology_generators(m).dual_loops;
  SingularitySet sing = {{10, 1}, {m.num_vertices() / 2 + 37, -1}, {m.num_vertices() / 3, 1}, {m.num_vertices() / 4, -1}};
  report("prescribed 4-RoSy, first solve (factorisation)", m.num_faces(), median_ms(runs, [&] {
           PrescribedFieldSolver solver(m, loops);
           solver.solve(4, sing);
         }));
  PrescribedFieldSolver solver(m, loops);
  auto move = [&](SingularitySet& s) {
    const int from = s.back().vertex;
    s = move_singularity(s, from, m.head(m.vertex_halfedge(from)));
  };
  report("prescribed re-solve after moving one singularity", m.num_faces(), median_ms(runs * 3, [&] {
           move(sing);
           solver.solve(4, sing);
         }));
  report("design_field (re-solve + integrate + read-back)", m.num_faces(), median_ms(runs * 3, [&] {
           move(sing);
           design_field(m, loops, solver, 4, sing, {});
         }));

  for (int faces : {10000, 40000}) {
    SceneParams p;
    p.mesh = {MeshSourceKind::primitive, "torus", faces, nullptr};
    p.N = 4;
    p.singularities = {{10, 1}, {faces / 4 + 13, -1}};
    Scene scene(p);
    const int F = scene.input_mesh().num_faces();
    std::vector<double> build, verify;  // per run, the warm-up's first (V8 optimises late: left out)
    const double total = median_ms(runs, [&] {
      const int v = scene.params().singularities[0].vertex;
      scene.move_singularity(v, scene.input_mesh().head(scene.input_mesh().vertex_halfedge(v)));
      build.push_back(scene.cover().build_ms);
      verify.push_back(scene.cover().verify_ms);
    });
    const auto timed_median = [](std::vector<double> v) {
      v.erase(v.begin());
      std::sort(v.begin(), v.end());
      return v[v.size() / 2];
    };
    report(("scene move, N=4 (field + cover + verify), " + std::to_string(F) + " faces").c_str(), F, total);
    std::printf("%-52s               cover build %.2f ms, verification %.2f ms (medians)\n", "", timed_median(build),
                timed_median(verify));
  }
  large_cover_timings(runs);
  if (table) return 0;
  realization_timings(runs);
  scene_realization_timings(runs);
  inflation_timings(runs);
  return 0;
}
