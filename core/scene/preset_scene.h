#pragma once
// The realization presets (the paper's figures 10-12, core/realize/realization_presets.h) as
// scenes that lessons and the page open by name: the preset's primitive, N, its
// singularities (prescribed, at the primitive's vertices nearest the preset's points), the
// generator holonomies under which the tube realization applies (tube_holonomy), its
// grouping into components of the essential cut graph, and the tube realization. A scene
// file or link names one as {"schema": 1, "preset": "sphere-6"} (scene_params.h).
#include <string>

#include "core/scene/scene_params.h"

namespace bcs {

// Throws Error listing the presets' names for an unknown one. `faces` > 0 builds the preset
// on a finer or coarser primitive (the same points, so the same singularities' places; for
// measuring how a realization scales with the base); 0 keeps the preset's own.
SceneParams preset_scene_params(const std::string& name, int faces = 0);

}  // namespace bcs
