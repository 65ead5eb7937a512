#pragma once
// The layer palette (core/cover/layer_palette.h, Okabe-Ito) as GLM colours for the passes and
// panels: the app and the CLI colour a cover alike. sRGB in [0,1].
#include <glm/glm.hpp>

#include "core/cover/layer_palette.h"

namespace bcs::web {

inline glm::vec3 palette_colour(int layer) {
  const Rgb c = layer_colour(layer);
  return {c[0], c[1], c[2]};
}

}  // namespace bcs::web
