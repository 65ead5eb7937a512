#include "web/ui/view_area.h"

#include <algorithm>

#include "imgui_internal.h"

namespace bcs::web {

namespace {
bool overlaps(const ScreenRect& a, const ScreenRect& b) {
  return a.x < b.x + b.w && b.x < a.x + a.w && a.y < b.y + b.h && b.y < a.y + a.h;
}
}  // namespace

ScreenRect free_view_area(ImVec2 canvas, const std::vector<ScreenRect>& covered) {
  // A best free rectangle has each side on the canvas's edge or on a window's: try them all
  // (a handful of windows: a few thousand candidates).
  std::vector<float> xs = {0, canvas.x}, ys = {0, canvas.y};
  for (const ScreenRect& r : covered) {
    xs.insert(xs.end(), {std::clamp(r.x, 0.0f, canvas.x), std::clamp(r.x + r.w, 0.0f, canvas.x)});
    ys.insert(ys.end(), {std::clamp(r.y, 0.0f, canvas.y), std::clamp(r.y + r.h, 0.0f, canvas.y)});
  }
  ScreenRect best{0, 0, canvas.x, canvas.y};
  float best_side = -1, best_area = -1;
  for (float x0 : xs)
    for (float x1 : xs)
      for (float y0 : ys)
        for (float y1 : ys) {
          if (x1 <= x0 || y1 <= y0) continue;
          const ScreenRect c{x0, y0, x1 - x0, y1 - y0};
          const float side = std::min(c.w, c.h), area = c.w * c.h;
          if (side < best_side || (side == best_side && area <= best_area)) continue;
          if (std::any_of(covered.begin(), covered.end(), [&](const ScreenRect& r) { return overlaps(c, r); })) continue;
          best = c, best_side = side, best_area = area;
        }
  return best;
}

std::vector<ScreenRect> panel_rects() {
  std::vector<ScreenRect> out;
  constexpr ImGuiWindowFlags transient = ImGuiWindowFlags_ChildWindow | ImGuiWindowFlags_Tooltip | ImGuiWindowFlags_Popup |
                                         ImGuiWindowFlags_NoMouseInputs;
  for (const ImGuiWindow* w : GImGui->Windows)
    if (w->Active && !w->Hidden && !w->IsFallbackWindow && !(w->Flags & transient)) out.push_back({w->Pos.x, w->Pos.y, w->Size.x, w->Size.y});
  return out;
}

PictureArea place_picture(const ScreenRect& free, ImVec2 canvas, glm::vec2 lo, glm::vec2 hi) {
  constexpr float kMargin = 0.95f;
  const glm::vec2 extent = glm::max(hi - lo, glm::vec2(1.0f));
  PictureArea a;
  a.scale = std::min(1.0f, kMargin * std::min(free.w / extent.x, free.h / extent.y));
  // The picture is scaled about the canvas's centre c, which lands at a.centre; a point p
  // goes to a.centre + scale (p - c). The middle of [lo, hi] goes to the middle of `free`.
  const glm::vec2 c(0.5f * canvas.x, 0.5f * canvas.y);
  const glm::vec2 middle = glm::vec2(free.x + 0.5f * free.w, free.y + 0.5f * free.h);
  a.centre = middle - a.scale * (0.5f * (lo + hi) - c);
  return a;
}

}  // namespace bcs::web
