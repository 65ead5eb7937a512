#include "web/render/palette.h"

namespace bcs::web {

glm::vec3 layer_colour(int layer) {
  static const glm::vec3 colours[kPaletteSize] = {
      {0.902f, 0.624f, 0.000f},  // orange
      {0.337f, 0.706f, 0.914f},  // sky blue
      {0.000f, 0.620f, 0.451f},  // bluish green
      {0.941f, 0.894f, 0.259f},  // yellow
      {0.000f, 0.447f, 0.698f},  // blue
      {0.835f, 0.369f, 0.000f},  // vermillion
      {0.800f, 0.475f, 0.655f},  // reddish purple
  };
  const int i = ((layer % kPaletteSize) + kPaletteSize) % kPaletteSize;
  return colours[i];
}

}  // namespace bcs::web
