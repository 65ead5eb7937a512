#pragma once
// Holonomy of an N-RoSy field along a closed dual loop, in multiples of 2 pi / N: going once
// around the loop, direction i comes back as direction (i + holonomy) mod N. It is the sum of
// the matchings (gaps) of the crossings. Around a vertex this is k_v mod N; around the 2g
// homology generators it is part of the field's design and decides, with the
// singularities, whether the branched cover is connected.
#include <vector>

#include "core/field/matching.h"
#include "core/mesh/homology.h"

namespace bcs {

int loop_holonomy(const SurfaceMesh& mesh, const EdgeMatching& matching, const DualLoop& loop);
std::vector<int> generator_holonomies(const SurfaceMesh& mesh, const EdgeMatching& matching,
                                      const std::vector<DualLoop>& generators);

}  // namespace bcs
