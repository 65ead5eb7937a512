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
// Usage: step_counts [faces=200000]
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

#include "core/scene/scene.h"

namespace {
// This thread's CPU time: on a loaded machine a step's wall time also counts the time it
// waited for a core; its CPU time is its own work.
double thread_cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}
}  // namespace

int main(int argc, char** argv) {
  using namespace bcs;
  const int faces = argc > 1 ? std::atoi(argv[1]) : 200000;
  Scene scene;
  std::unique_ptr<SceneJob> job =
      scene.make_job([&](Scene& s) { s.set_mesh({MeshSourceKind::primitive, "torus", faces, nullptr, {}}); });
  double longest = 0, total = 0, longest_cpu = 0;
  std::string longest_name, longest_cpu_name;
  for (int i = 1; job && !job->done(); ++i) {
    const std::string name = job->step_name();
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = thread_cpu_ms();
    CALLGRIND_START_INSTRUMENTATION;
    CALLGRIND_TOGGLE_COLLECT;
    job->step();
    CALLGRIND_TOGGLE_COLLECT;
    const std::string trigger = std::to_string(i) + " " + name;
    CALLGRIND_DUMP_STATS_AT(trigger.c_str());
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    const double cpu = thread_cpu_ms() - c0;
    std::printf("%4d %9.1f ms %9.1f ms cpu  %s\n", i, ms, cpu, name.c_str());
    total += ms;
    if (ms > longest) longest = ms, longest_name = name;
    if (cpu > longest_cpu) longest_cpu = cpu, longest_cpu_name = name;
  }
  if (job) scene.finish(*job);
  std::printf("%d-face torus: %d steps, longest %.1f ms (%s), total %.0f ms; longest in CPU time %.1f ms (%s)\n",
              scene.mesh().input.num_faces(), job ? job->steps_run() : 0, longest, longest_name.c_str(), total,
              longest_cpu, longest_cpu_name.c_str());
}
