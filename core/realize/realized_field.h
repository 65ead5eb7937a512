#pragma once
// The lifted field (the N = 1 field a cover carries: on each cover face its direction of the
// base's N-RoSy field) on a realization, pushed forward onto each realized face as the cover
// check does for moved positions (core/cover/lifted_field.h): it turns with a turned layer
// and shears with a smoothed face, the field the realized surface really carries.
#include <vector>

#include "core/cover/branched_cover.h"
#include "core/field/rosy_field.h"

namespace bcs {

// Angles in face_frames(realized); `realized` has the cover's connectivity. Throws MeshError
// for a degenerate realized or base face (no tangent plane).
RosyField realized_lifted_field(const BranchedCover& cover, const SurfaceMesh& base, const RosyField& field,
                                const SurfaceMesh& realized);
// Per cover vertex: the index of that field measured on the realized geometry (principal
// matching with the realized transport and angle defects); it must be
// (k - N) / gcd(k, N) + 1 over a base vertex of index k / N, as on the colocated cover.
std::vector<int> realized_lifted_indices(const BranchedCover& cover, const SurfaceMesh& base, const RosyField& field,
                                         const SurfaceMesh& realized);

}  // namespace bcs
