#pragma once
// The scene's cover as a triangle soup for files (OBJ, GLB): the cover's own vertices and
// faces either way, so a file always carries the exact topology; only the positions differ.
//  - exact: every cover vertex at its base vertex (colocated), the cover over the base's
//    geometry (what the CLI writes without --realization);
//  - shown: where the app draws it: the scene's layer layout (the stacked spread and the
//    explode amount along z, each layer's transform; core/realize/layer_placement.h), a
//    vertex shared by several layers (along the essential cut graph, at ramification points)
//    at the mean of its layers' places.
#include "core/common/enum_names.h"
#include "core/mesh/triangle_soup.h"
#include "core/realize/realization.h"

namespace bcs {

class Scene;

enum class CoverPositions { exact, shown };
inline constexpr EnumName<CoverPositions> kCoverPositionsNames[] = {
    {CoverPositions::exact, "exact"},
    {CoverPositions::shown, "as-shown"},
};

// The spacing between consecutive layers, in bounding radii of the cover base, that a layer
// layout draws: stacked counts 1, colocated 0, plus `explode`; times kDefaultLayerSpacing.
double layout_spacing_radii(RealizationMode mode, double explode);

TriangleSoup scene_cover_soup(const Scene& scene, CoverPositions positions);

}  // namespace bcs
