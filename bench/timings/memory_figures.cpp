// Memory the scene's heavy stages take at their peak (issue 12, the budget's estimates in
// core/scene/memory_budget.h), measured in wasm the way the app's heap sees it: one stage of
// one scene per process, run as the app runs it (a SceneJob's steps), with malloc's bytes in
// use just before the stage and its footprint (the heap it has taken from the system, which
// in wasm never shrinks: dlmalloc is built with MORECORE_CANNOT_TRIM) once the stage is done.
// footprint - in use is at least the stage's extra peak (its memory lies inside the footprint
// at its peak), so the figure per face errs on the safe side.
//   field stages (per face of the input mesh): prescribed (the Laplacian's factorisation and
//   the designed field's solve), smoothest (the connection Laplacian's factorisation and its
//   iterations); realization stages (per colocated cover triangle): laplacian, deformation
//   (laplacian + the default handles), tubes (FACES 0: preset sphere-10, 1: torus-cut-a,
//   more: sphere-10 on a sphere of FACES faces).
// Usage: memory_figures STAGE [FACES] [N]   (node build/wasm/bench/timings/memory_figures.js ...)
#include <malloc.h>

#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>

#include "core/scene/preset_scene.h"
#include "core/scene/scene.h"

using namespace bcs;

namespace {

struct Heap {
  long long in_use, footprint;
};
Heap heap() {
  const struct mallinfo m = mallinfo();
  return {static_cast<long long>(m.uordblks), static_cast<long long>(m.arena)};
}

SceneParams torus(int faces, int N) {
  SceneParams p;
  p.mesh = {MeshSourceKind::primitive, "torus", faces, nullptr};
  p.N = N;
  p.singularities = {{10, 1}, {faces / 4 + 13, -1}};
  return p;
}

// Runs `edit` on `scene` as a job; `starts(step name)` says where the stage measured begins
// (the bytes in use are read just before that step), `ends(step name)` where it is over.
void measure(Scene& scene, const std::function<void(Scene&)>& edit, const std::function<bool(const std::string&)>& starts,
             const std::function<bool(const std::string&)>& ends, const char* what, long long per) {
  auto job = scene.make_job(edit);
  Heap before{-1, 0}, after{0, 0};
  while (job && !job->done()) {
    const std::string name = job->step_name();
    if (before.in_use < 0 && starts(name)) before = heap();
    if (before.in_use >= 0 && after.in_use == 0 && ends(name)) after = heap();
    job->step();
  }
  if (after.in_use == 0) after = heap();
  if (job) scene.finish(*job);
  const long long extra = after.footprint - before.in_use;
  std::printf("%-12s per %9lld: in use before %7.1f MB, footprint after %7.1f MB: %6.1f bytes each\n", what, per,
              before.in_use / 1048576.0, after.footprint / 1048576.0, static_cast<double>(extra) / per);
}

bool prefix(const std::string& s, const char* p) { return s.rfind(p, 0) == 0; }

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: memory_figures prescribed|smoothest|laplacian|deformation|tubes [faces] [N]\n");
    return 2;
  }
  const std::string stage = argv[1];
  const int faces = argc > 2 ? std::atoi(argv[2]) : 20000;
  const int N = argc > 3 ? std::atoi(argv[3]) : 2;
  if (stage == "prescribed" || stage == "smoothest") {
    Scene scene(torus(400, N));  // small: the stage's memory is the big mesh's
    SceneParams p = torus(faces, N);
    if (stage == "smoothest") p.field_mode = FieldMode::smoothest, p.singularities = {};
    const char* first = stage == "smoothest" ? "setting up the connection Laplacian" : "factorising the surface's Laplacian";
    measure(scene, [&](Scene& s) { s.apply(p); }, [&](const std::string& n) { return prefix(n, first); },
            [](const std::string& n) { return prefix(n, "splitting singular edges"); }, stage.c_str(), faces);
    return 0;
  }
  // tubes: FACES 0 the preset sphere-10, 1 torus-cut-a, more: sphere-10 on a sphere of FACES faces.
  const SceneParams tubes = faces == 1 ? preset_scene_params("torus-cut-a") : preset_scene_params("sphere-10", faces > 1 ? faces : 0);
  Scene scene = stage == "tubes" ? Scene(tubes) : Scene(torus(faces, N));
  if (stage == "tubes") scene.set_realization(RealizationMode::colocated);
  const long long triangles = scene.cover().cover.mesh.num_faces();
  const auto any = [](const std::string&) { return true; };
  const auto never = [](const std::string&) { return false; };
  if (stage == "laplacian" || stage == "tubes") {
    const RealizationMode mode = stage == "tubes" ? RealizationMode::tubes : RealizationMode::laplacian;
    measure(scene, [&](Scene& s) { s.set_realization(mode); }, any, never, stage.c_str(), triangles);
  } else if (stage == "deformation") {
    scene.set_realization(RealizationMode::laplacian);
    measure(scene, [&](Scene& s) { s.use_default_deformation_handles(); }, any, never, stage.c_str(), triangles);
  } else {
    std::fprintf(stderr, "unknown stage %s\n", stage.c_str());
    return 2;
  }
  return 0;
}
