// The steps of a staged heavy edit (issue 12: no step blocks the page for more than about
// 100 ms), natively: runs the SceneJob of "a FACES-face torus with its smoothest field" (what
// the page's setScenePrimitiveStaged('torus', FACES) runs) one step at a time and prints each
// step's name, wall time and thread CPU time (the wall time on a loaded machine also counts
// the waits for a core). Under callgrind it also dumps the cost of each step on its own
// (the dump's trigger is the step number and name), so instruction counts per step are
// load-independent:
//   valgrind --tool=callgrind --collect-atstart=no --callgrind-out-file=/tmp/steps.%p
//       build/native/bench/timings/step_counts 200000
//   grep -H -e '^desc: Trigger' -e '^totals:' /tmp/steps.*   (one "totals" per step)
// Usage: step_counts [faces=200000] [realization: colocated|stacked|laplacian|tubes [N=4]]
//   (with a realization: then a prescribed N-field with one +-1 pair (tubes: the preset
//   sphere-10 on a FACES-face sphere), the realization, and its measurement, each a job)
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <time.h>

#if __has_include(<valgrind/callgrind.h>)
#include <valgrind/callgrind.h>
#else  // no valgrind headers: wall times only
#define CALLGRIND_START_INSTRUMENTATION
#define CALLGRIND_TOGGLE_COLLECT
#define CALLGRIND_DUMP_STATS_AT(x) (void)(x)
#endif

#include "core/common/enum_names.h"
#include "core/scene/preset_scene.h"
#include "core/scene/scene.h"

namespace {
using namespace bcs;

// This thread's CPU time: on a loaded machine a step's wall time also counts the time it
// waited for a core; its CPU time is its own work.
double thread_cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

// Runs `job` one step at a time, printing each step (and, under callgrind, dumping it);
// returns the longest step's wall time and name.
std::pair<double, std::string> run_steps(Scene& scene, std::unique_ptr<SceneJob> job, int& numbered) {
  double longest = 0, total = 0, longest_cpu = 0;
  std::string longest_name, longest_cpu_name;
  const int first = numbered;
  for (; job && !job->done(); ++numbered) {
    const std::string name = job->step_name();
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = thread_cpu_ms();
    CALLGRIND_START_INSTRUMENTATION;
    CALLGRIND_TOGGLE_COLLECT;
    job->step();
    CALLGRIND_TOGGLE_COLLECT;
    const std::string trigger = std::to_string(numbered) + " " + name;
    CALLGRIND_DUMP_STATS_AT(trigger.c_str());
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    const double cpu = thread_cpu_ms() - c0;
    std::printf("%4d %9.1f ms %9.1f ms cpu  %s\n", numbered, ms, cpu, name.c_str());
    total += ms;
    if (ms > longest) longest = ms, longest_name = name;
    if (cpu > longest_cpu) longest_cpu = cpu, longest_cpu_name = name;
  }
  if (job) scene.finish(*job);
  std::printf("  %d steps, longest %.1f ms (%s), total %.0f ms; longest in CPU time %.1f ms (%s)\n", numbered - first, longest,
              longest_name.c_str(), total, longest_cpu, longest_cpu_name.c_str());
  return {longest, longest_name};
}
}  // namespace

int main(int argc, char** argv) {
  const int faces = argc > 1 ? std::atoi(argv[1]) : 200000;
  const std::string mode = argc > 2 ? argv[2] : "";
  const int N = argc > 3 ? std::atoi(argv[3]) : 4;
  Scene scene;
  int numbered = 1;
  auto [longest, longest_name] = run_steps(
      scene, scene.make_job([&](Scene& s) { s.set_mesh({MeshSourceKind::primitive, "torus", faces, nullptr, {}}); }), numbered);
  std::printf("%d-face torus with its smoothest field\n", scene.mesh().input.num_faces());
  if (!mode.empty()) {
    // A realization of the cover of a +-1 pair at N (tubes: of the preset sphere-10 on a
    // FACES-face sphere), then its measurement.
    const RealizationMode m = parse_enum(kRealizationModeNames, mode, "the realization");
    run_steps(scene, scene.make_job([&](Scene& s) {
      SceneParams p = s.params();
      if (m == RealizationMode::tubes) {  // the tubes need trivial holonomy: the preset's sphere
        p = preset_scene_params("sphere-10", faces);
        p.realization = RealizationMode::colocated;
      } else {
        p.N = N;
        p.field_mode = FieldMode::prescribed;
        p.singularities = {{0, 1}, {scene.mesh().input.num_vertices() / 2, -1}};
      }
      s.apply(p);
    }), numbered);
    run_steps(scene, scene.make_job([&](Scene& s) { s.set_realization(m); }), numbered);
    run_steps(scene, scene.make_job([](Scene& s) { s.measure_realization(); }), numbered);
    std::printf("%d-fold cover of %d faces, %s realization\n", scene.params().N, scene.cover_base().num_faces(), mode.c_str());
  }
}
