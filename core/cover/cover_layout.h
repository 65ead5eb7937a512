#pragma once
// Where to put a cover's vertices, for files and viewers (the layers' colours:
// core/cover/layer_palette.h).
// Colocated (the default) keeps every cover vertex at its base vertex, so OBJ/PLY carry the
// exact topology over the base geometry. Stacked lifts layer l by l * spacing along +z, a
// first look at the layers; a cover vertex shared by several layers (along the essential
// cut graph, at ramification points) sits at the mean height of the layers of its corners.
#include <vector>

#include "core/cover/branched_cover.h"

namespace bcs {

std::vector<Vec3> stacked_positions(const BranchedCover& cover, double spacing);

}  // namespace bcs
