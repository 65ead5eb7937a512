#pragma once
// Where the ImGui windows start, and how they stay inside the canvas. On a wide canvas: View
// top-left, Topology top-right, Scene bottom-left, open. On a narrow one (a phone, a small
// iframe) they would hide the surface, so View and Scene start folded at the top and bottom
// and Topology shows its summary lines under View. The layout is re-applied whenever the
// canvas crosses between the two, and is otherwise left to the user (windows can be moved
// and folded), within one rule: no window ever extends past the canvas. A window taller than
// the room it has scrolls inside; one that touches the canvas's bottom (or right) edge grows
// up (or left) from it, so the Scene window at the bottom opens upwards.
#include "imgui.h"

namespace bcs::web {

struct PanelLayout {
  bool compact = false;
  ImGuiCond cond = ImGuiCond_FirstUseEver;  // ImGuiCond_Always on a frame that re-lays out
};

constexpr float kCompactPanelWidth = 560;  // CSS pixels of canvas below which the layout is compact
constexpr float kPanelMargin = 8;          // CSS pixels between a window and the canvas's edge

// Once per frame, before the windows are drawn.
void update_panel_layout(float css_width);
const PanelLayout& panel_layout();

// Right before ImGui::Begin(name): on a re-layout (or the window's first frame) puts the
// window's `pivot` corner ((0, 0) top-left, (1, 1) bottom-right) at `start`; otherwise keeps
// where the user left it, moved and size-limited so that the whole window, whatever its
// contents, lies inside the canvas. `min_size` / `max_size` are the window's own limits
// (CSS pixels), narrowed to the room the canvas has.
void place_panel(const char* name, ImVec2 start, ImVec2 pivot, ImVec2 min_size, ImVec2 max_size);

}  // namespace bcs::web
