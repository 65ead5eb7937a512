#pragma once
// What the user chose about the view (not about the mathematics): the panels and the bridge
// edit it, the renderer reads it. Colours are sRGB in [0,1].
#include <string>

#include <glm/glm.hpp>

#include "core/common/enum_names.h"
#include "web/render/camera.h"

namespace bcs::web {

// How surfaces are drawn: opaque, translucent by dual depth peeling (order-independent), or
// translucent by plain blending in submission order (the fallback; order-dependent).
enum class SurfaceMode { opaque, peeling, blending };
inline constexpr EnumName<SurfaceMode> kSurfaceModeNames[] = {
    {SurfaceMode::opaque, "opaque"}, {SurfaceMode::peeling, "peeling"}, {SurfaceMode::blending, "blending"}};

struct ViewOptions {
  SurfaceMode mode = SurfaceMode::opaque;
  int peels = 4;                                   // dual depth peels: up to 2 x peels layers
  float opacity = 0.55f;                           // of every layer in translucent modes
  bool silhouette = true;
  bool wireframe = false;
  float wire_width = 1.0f;                         // CSS pixels
  glm::vec3 background{0.94f, 0.95f, 0.97f};
  glm::vec3 surface_colour{0.34f, 0.61f, 0.84f};   // a soft sky blue
  UpAxis up = UpAxis::z;
  bool show_panels = true;                         // the ImGui windows in the canvas
};

}  // namespace bcs::web
