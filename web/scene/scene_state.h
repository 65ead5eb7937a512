#pragma once
// state().scene: the facts of the scene shown, for tests, lessons and host pages (the keys:
// web/README.md, "Scene"). Every number is the core's (the stages' reports), none recomputed.
#include <nlohmann/json.hpp>

namespace bcs::web {

class SceneView;

nlohmann::json scene_state_json(const SceneView& view);

}  // namespace bcs::web
