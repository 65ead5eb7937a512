#pragma once
// Layer colours: the Okabe-Ito palette (Okabe & Ito 2008), distinguishable with the common
// colour-vision deficiencies. Black is left out (it is the line colour). sRGB in [0,1].
#include <glm/glm.hpp>

namespace bcs::web {

constexpr int kPaletteSize = 7;
glm::vec3 layer_colour(int layer);  // cycles through the palette

}  // namespace bcs::web
