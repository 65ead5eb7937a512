#pragma once
// Where to put a cover's vertices and which colour each layer gets, for files and viewers.
// Colocated (the default) keeps every cover vertex at its base vertex, so OBJ/PLY carry the
// exact topology over the base geometry. Stacked lifts layer l by l * spacing along +z, a
// first look at the layers; a cover vertex shared by several layers (along the essential
// cut graph, at ramification points) sits at the mean height of the layers of its corners.
#include <array>
#include <vector>

#include "core/cover/branched_cover.h"

namespace bcs {

std::vector<Vec3> stacked_positions(const BranchedCover& cover, double spacing);
// One RGB colour in [0,1] per cover face, by layer (hues spread around the colour wheel).
std::vector<std::array<float, 3>> layer_colors(const BranchedCover& cover);

}  // namespace bcs
