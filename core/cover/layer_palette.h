#pragma once
// The one layer palette of the project (the CLI's .glb, the app's surfaces, panels and .glb):
// Okabe-Ito (Okabe & Ito 2008), distinguishable with the common colour-vision deficiencies.
// Black is left out (it is the line colour). sRGB in [0,1]; layer l gets entry l mod 7.
#include <array>
#include <vector>

#include "core/cover/branched_cover.h"

namespace bcs {

using Rgb = std::array<float, 3>;

inline constexpr Rgb kLayerPalette[] = {
    {0.902f, 0.624f, 0.000f},  // orange
    {0.337f, 0.706f, 0.914f},  // sky blue
    {0.000f, 0.620f, 0.451f},  // bluish green
    {0.941f, 0.894f, 0.259f},  // yellow
    {0.000f, 0.447f, 0.698f},  // blue
    {0.835f, 0.369f, 0.000f},  // vermillion
    {0.800f, 0.475f, 0.655f},  // reddish purple
};
inline constexpr int kLayerPaletteSize = static_cast<int>(std::size(kLayerPalette));

// The colour of layer `layer` (any integer: the palette cycles, negatives too).
constexpr Rgb layer_colour(int layer) {
  return kLayerPalette[((layer % kLayerPaletteSize) + kLayerPaletteSize) % kLayerPaletteSize];
}

// One colour per cover face: its layer's.
std::vector<Rgb> cover_face_colours(const BranchedCover& cover);

}  // namespace bcs
