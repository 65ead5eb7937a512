#pragma once
// Where the ImGui windows start. On a wide canvas: View top-left, Topology top-right, Scene
// bottom-left, open. On a narrow one (a phone, a small iframe) they would hide the surface,
// so View and Scene start folded at the top and bottom and Topology shows its summary lines
// under View. The layout is re-applied whenever the canvas crosses between the two, and is
// otherwise left to the user (windows can be moved and folded).
#include "imgui.h"

namespace bcs::web {

struct PanelLayout {
  bool compact = false;
  ImGuiCond cond = ImGuiCond_FirstUseEver;  // ImGuiCond_Always on a frame that re-lays out
};

constexpr float kCompactPanelWidth = 560;  // CSS pixels of canvas below which the layout is compact

// Once per frame, before the windows are drawn.
void update_panel_layout(float css_width);
const PanelLayout& panel_layout();

}  // namespace bcs::web
