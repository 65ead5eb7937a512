#include "web/ui/panel_layout.h"

#include <algorithm>
#include <map>
#include <string>

#include "imgui_internal.h"

namespace bcs::web {

namespace {
PanelLayout g_layout;
bool g_first = true;

// Per window and axis: does it grow from its low edge (top, left) or its high edge?
struct Anchor {
  bool high[2] = {false, false};
  bool placed = false;  // the start position has taken effect (ImGui defers it while it measures a new window)
};
std::map<std::string, Anchor> g_anchors;

float axis(const ImVec2& v, int a) { return a == 0 ? v.x : v.y; }
void set_axis(ImVec2& v, int a, float value) { (a == 0 ? v.x : v.y) = value; }
}  // namespace

void update_panel_layout(float css_width) {
  const bool compact = css_width < kCompactPanelWidth;
  g_layout.cond = (g_first || compact != g_layout.compact) ? ImGuiCond_Always : ImGuiCond_FirstUseEver;
  g_layout.compact = compact;
  g_first = false;
}

const PanelLayout& panel_layout() { return g_layout; }

void place_panel(const char* name, ImVec2 start, ImVec2 pivot, ImVec2 min_size, ImVec2 max_size) {
  const ImVec2 canvas = ImGui::GetIO().DisplaySize;
  const float m = kPanelMargin;
  const ImVec2 room(std::max(canvas.x - 2 * m, 1.0f), std::max(canvas.y - 2 * m, 1.0f));
  const ImGuiWindow* w = ImGui::FindWindowByName(name);
  Anchor& anchor = g_anchors[name];
  ImVec2 limit(std::min(max_size.x, room.x), std::min(max_size.y, room.y));
  if (!w || g_layout.cond == ImGuiCond_Always || !anchor.placed) {
    anchor.high[0] = pivot.x > 0.5f;
    anchor.high[1] = pivot.y > 0.5f;
    anchor.placed = w && w->HiddenFramesCannotSkipItems == 0;
    ImGui::SetNextWindowPos(start, ImGuiCond_Always, pivot);
    for (int a = 0; a < 2; ++a) {  // from the start too it grows no further than the canvas's edge
      const float from = axis(start, a), room_left = anchor.high[a] ? from - m : axis(canvas, a) - m - from;
      set_axis(limit, a, std::max(1.0f, std::min(axis(limit, a), room_left)));
    }
  } else {
    // Keep the edge it grows from where it is (within the canvas), and let it grow only as
    // far as the opposite edge of the canvas; ImGui then scrolls what does not fit.
    ImVec2 pos, piv;
    for (int a = 0; a < 2; ++a) {
      const float lo = axis(w->Pos, a), size = axis(w->Size, a), hi = lo + size;
      const float edge = axis(canvas, a) - m, fit = std::min(size, axis(room, a));
      const bool at_low = lo <= m + 0.5f, at_high = hi >= edge - 0.5f;
      if (at_high && !at_low) anchor.high[a] = true;
      if (at_low && !at_high) anchor.high[a] = false;
      if (anchor.high[a]) {
        const float bottom = std::clamp(hi, m + fit, edge);
        set_axis(pos, a, bottom);
        set_axis(piv, a, 1.0f);
        set_axis(limit, a, std::min(axis(limit, a), bottom - m));
      } else {
        const float top = std::clamp(lo, m, std::max(m, edge - fit));
        set_axis(pos, a, top);
        set_axis(piv, a, 0.0f);
        set_axis(limit, a, std::min(axis(limit, a), edge - top));
      }
    }
    ImGui::SetNextWindowPos(pos, ImGuiCond_Always, piv);
  }
  ImGui::SetNextWindowSizeConstraints(ImVec2(std::min(min_size.x, limit.x), std::min(min_size.y, limit.y)), limit);
}

}  // namespace bcs::web
