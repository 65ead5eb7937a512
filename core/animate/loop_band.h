#pragma once
// The band round a closed loop of cover vertices: the faces whose three vertices lie within
// width / 2 of the loop (`distance`: edge-path distances from the loop's vertices) or next
// to it, with ears trimmed. Handle inflation morphs it; loop tightening (handle_loops.h)
// shortens the loop inside it. It is usable when it is a cylinder (Euler characteristic 0,
// two boundary loops, no pinched vertex) and no face has its three corners on one boundary.
#include <string>
#include <vector>

#include "core/animate/region_patch.h"
#include "core/cover/branched_cover.h"

namespace bcs {

struct LoopBand {
  RegionPatch patch;
  std::string problem;  // empty when the band is a usable cylinder
};

// `loop`: the loop's cover vertices; `width` in mesh units.
LoopBand loop_band(const BranchedCover& cover, const SurfaceMesh& base, const std::vector<int>& loop,
                   const std::vector<double>& distance, double width);

}  // namespace bcs
