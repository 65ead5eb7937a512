#pragma once
// The scene's cover as a triangle soup for files (OBJ, GLB): a cover's own vertices and faces
// either way, so a file always carries a verified cover's exact topology.
//  - exact: the scene's cover with every lift at its base vertex (colocated), the cover over
//    the base's geometry (what the CLI writes without --realization);
//  - shown: the scene's realization as the app draws it (realization_stage.h: the layer
//    layout's spread, explode and per-layer transforms, the Laplacian or tube placement, the
//    deformation and animation); for tubes that is the cover on the refined base.
#include "core/common/enum_names.h"
#include "core/mesh/triangle_soup.h"

namespace bcs {

class Scene;

enum class CoverPositions { exact, shown };
inline constexpr EnumName<CoverPositions> kCoverPositionsNames[] = {
    {CoverPositions::exact, "exact"},
    {CoverPositions::shown, "as-shown"},
};

TriangleSoup scene_cover_soup(const Scene& scene, CoverPositions positions);

}  // namespace bcs
