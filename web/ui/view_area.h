#pragma once
// The part of the canvas that no panel covers, where the picture goes (issue 13: panels must
// not hide what they describe). The camera keeps framing the whole canvas as before; the app
// then moves that picture (the outline of the drawn surfaces' bounding spheres) into the
// largest free rectangle, shrunk to fit. It does so again whenever that rectangle changes
// (windows open, fold, move, the canvas resizes) or the camera is reset, and not while the
// user orbits or zooms, so the picture does not breathe under the pointer.
#include <vector>

#include "imgui.h"
#include "web/render/camera.h"

namespace bcs::web {

struct ScreenRect {
  float x = 0, y = 0, w = 0, h = 0;  // CSS pixels, canvas origin, y down
};

// The rectangle of the canvas meeting none of `covered` with the longest shorter side (the
// surfaces are framed as a sphere: its image needs a square), ties to the larger area; the
// whole canvas when nothing is free.
ScreenRect free_view_area(ImVec2 canvas, const std::vector<ScreenRect>& covered);

// The ImGui windows that cover the canvas this frame: root windows begun this frame and not
// hidden, less ImGui's implicit "Debug" window, tooltips, popups (a combo's list comes and goes) and windows that take no
// input (the component label, which follows the surfaces). Call after the windows were drawn.
std::vector<ScreenRect> panel_rects();

// The full-canvas picture moved into `free`: what lay in [lo, hi] on the whole canvas (CSS
// pixels, as the camera frames it) is centred in `free` and scaled to fit it with a margin,
// never enlarged (the camera's own framing and the user's zoom decide the largest size).
PictureArea place_picture(const ScreenRect& free, ImVec2 canvas, glm::vec2 lo, glm::vec2 hi);

}  // namespace bcs::web
