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

// Throws Error listing the presets' names for an unknown one.
SceneParams preset_scene_params(const std::string& name);

}  // namespace bcs
