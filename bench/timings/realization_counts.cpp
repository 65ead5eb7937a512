// The self-intersection count of every realization of every preset (issue 10's closing-note
// table), through the scene as the app computes it: each preset's scene, its realization
// set to each mode in turn and measured. Prints a Markdown table, and the measured genus
// beside the preset's so a wrong realization shows. Natively or in wasm (same source).
// Usage: realization_counts [preset ...]
#include <cstdio>
#include <string>
#include <vector>

#include "core/common/error.h"
#include "core/realize/realization_presets.h"
#include "core/scene/preset_scene.h"
#include "core/scene/scene.h"

using namespace bcs;

int main(int argc, char** argv) {
  std::vector<std::string> names(argv + 1, argv + argc);
  if (names.empty())
    for (const RealizationPreset& p : realization_presets()) names.push_back(p.name);
  std::printf("| preset | genus | cover faces | colocated | stacked | laplacian | tubes (cover faces) |\n|---|---|---|---|---|---|---|\n");
  for (const std::string& name : names) {
    Scene s(preset_scene_params(name));
    std::string row = "| " + name + " | " + std::to_string(realization_preset(name).genus) + " | " +
                      std::to_string(s.cover().cover.mesh.num_faces()) + " |";
    for (RealizationMode mode : {RealizationMode::colocated, RealizationMode::stacked, RealizationMode::laplacian,
                                 RealizationMode::tubes}) {
      try {
        s.set_realization(mode);
        s.measure_realization();
        const RealizationStage& r = s.realization();
        row += " " + std::to_string(*r.self_intersections);
        if (r.check->report.genus != realization_preset(name).genus || !r.check->ok()) row += " (check FAILED)";
        if (mode == RealizationMode::tubes) row += " (" + std::to_string(r.cover->cover.mesh.num_faces()) + ")";
        row += " |";
      } catch (const Error& e) {
        row += std::string(" refused: ") + e.what() + " |";
      }
    }
    std::printf("%s\n", row.c_str());
  }
  return 0;
}
