#pragma once
// The cover tools' pointer side (web/README.md, "Cover tools"): a press on a docking station
// drags it (fibers and "move layers" tools), on a layer with "move layers" drags the layer, on
// a tube with "reroute tube" draws its new path, and with "select handles" a click toggles the
// cover face under it and a drag draws a lasso. Moves go to PartDrag (one edit per frame, one
// undo step per drag); strokes become edits on release. A press and release without moving
// on a station is a click (app.pick: an animation's target). Coordinates are CSS pixels.
#include "web/platform/app.h"
#include "web/platform/input_router.h"

namespace bcs::web {

// An event bridge.cpp's pointer() forwards (via scene_pointer); true when a cover tool used it.
bool cover_pointer(App& app, PointerPhase phase, PointerKind kind, float x, float y, int button);
// The cover faces of realization().cover whose centroids project inside the screen polygon.
std::vector<int> faces_in_lasso(App& app, const std::vector<glm::vec2>& polygon);
// A tube's stroke (CSS pixels) made 3D on the plane through `through` (world) facing the
// camera, in the realization's coordinates (what Scene::reroute_tube takes).
std::vector<Vec3> stroke_points(App& app, const std::vector<glm::vec2>& screen, const glm::vec3& through);

}  // namespace bcs::web
