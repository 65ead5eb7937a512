#pragma once
// Routing tubes round what they could hit (issue 10: re-routing after a station move), on the
// shapes of tube_clearance.h. A tube that is not clear is routed: its Bezier path is raised
// in degree until it has four via points (the same curve, its straight runs made explicit),
// then the via points descend the gradient of its squared shortfalls (the samples' gradients
// carried to the control points by the Bernstein weights) with a step that grows while the
// shortfall falls and halves when it does not. Tubes are routed in turn, each against the
// others as they are then, a few sweeps, until every one is clear. A tube that is clear is
// never touched, so a default layout that clears stays as it was.
//
// A station that is moved is first kept out of the other stations' balls and out of the
// layers (`clamp_station`): pushed out along the shortest way, so a dragged station slides
// round what it meets. Its tubes, and every tube it or they then block, are routed.
#include <string>
#include <vector>

#include "core/realize/tube_clearance.h"

namespace bcs {

struct RouteResult {
  std::vector<int> routed;   // tubes whose paths were changed (i * N + l)
  std::vector<int> touching; // tubes that still touch something (margin 0) after routing
};

// Routes the tubes of `which` that are not clear, then any other tube they come to block.
RouteResult route_tubes(const TubeClearance& c, TubeLayout& layout, std::vector<int> which);

// The tubes of `layout` that are not clear with `margin` (in tube radii).
std::vector<int> tubes_not_clear(const TubeClearance& c, const TubeLayout& layout, double margin);

// `wanted` with its translation moved to the nearest place (by steps along the shortest way
// out) where the station's ball keeps a quarter of its radius from every other station's
// ball and from every layer.
LayerTransform clamp_station(const TubeClearance& c, const TubeLayout& layout, int component, LayerTransform wanted);

}  // namespace bcs
