#pragma once
// The scene's side of the JS bridge (web/README.md, "Scene"): named commands the bridge's
// call() forwards when its own table has no such name, the pointer and key hooks that let
// the scene take a press on a singularity glyph (dragging it) or Ctrl-Z / Ctrl-Y, and embind
// entry points for bytes (sample and user mesh files, scene files, exports).
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "web/platform/input_router.h"

namespace bcs::web {

class App;

// nullopt when `name` is not a scene command. Throws bcs::Error (one line) when an edit fails;
// the scene is then unchanged.
std::optional<nlohmann::json> scene_command(App& app, const std::string& name, const nlohmann::json& args);
// An event bridge.cpp's pointer() forwards; returns true when the scene used it.
bool scene_pointer(App& app, PointerPhase phase, PointerKind kind, float x, float y, int button);
// The singular vertex whose glyph is within 10 CSS pixels of (x, y), or -1.
int singularity_under(App& app, float x, float y);
// The cover vertex whose ramification glyph is within 10 CSS pixels of (x, y), or -1.
int ramification_under(App& app, float x, float y);
// mods: 1 ctrl, 2 shift, 4 alt, 8 meta. Returns true when used.
bool scene_key(App& app, const std::string& key, int mods);

// The scene JSON with the camera stored as view_json; without mesh data when asked.
std::string scene_json_with_view(App& app, bool include_mesh_data);
// Applies a scene JSON (and the sample's bytes for kind "sample"); restores the camera.
void apply_scene_json(App& app, const std::string& json, const std::string* sample_bytes);

}  // namespace bcs::web
