#pragma once
// Where the named ImGui controls were drawn in the last frame (CSS pixels, canvas origin),
// so tests and lessons can point at a control ("click Wireframe") through the bridge.
#include <string>

#include <nlohmann/json.hpp>

namespace bcs::web {

void clear_ui_items();                        // at the start of each frame's UI
void note_ui_item(const std::string& name);   // right after an ImGui widget: records its rect
void note_ui_window(const std::string& name); // inside a window: its whole rect, as "window:NAME"
nlohmann::json ui_items();                    // {name: {x, y, w, h}}
// Every widget drawn in the last frame, in order: [{window, label (as shown), x, y, w, h}].
nlohmann::json ui_controls();
// Every ImGui window shown in the last frame (between frames: the one drawn), child windows aside: [{name, x, y, w, h,
// collapsed, kind}], kind "panel", "popup", "tooltip" or "label" (takes no input).
nlohmann::json ui_windows();

}  // namespace bcs::web
