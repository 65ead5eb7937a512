#pragma once
// The lifted field: the N = 1 field a cover carries, on each cover face its direction of the
// base's N-RoSy field (docs/math.md, section 7). On a cover whose positions are not
// its base's (a realization: stacked, placed, turned or smoothed layers) each face's vector is
// pushed forward through the affine map from its base triangle onto the cover triangle
// (corner i onto corner i), so it turns with a turned layer and shears with a smoothed face:
// the field the moved surface really carries. Projecting the base's 3D vector onto the moved
// face instead is meaningless once a face turns, and the indices measured from it fail.
// The cover check (verify_cover.h) and the realizations (core/realize/realized_field.h) both
// measure with it.
#include <array>
#include <vector>

#include "core/field/face_frames.h"
#include "core/field/rosy_field.h"

namespace bcs {

// v, tangent to triangle `from` = (a, b, c), written as x (b - a) + y (c - a), mapped to
// x (b' - a') + y (c' - a') on `to`. `from` must not be degenerate (face_frames refuses those).
Vec3 push_forward(const std::array<Vec3, 3>& from, const std::array<Vec3, 3>& to, const Vec3& v);

// Angles in `cover_frames` (face_frames of `cover`); per cover face its base face and the
// direction of the base's field it carries. `base_frames` are face_frames(base).
RosyField lifted_field(const SurfaceMesh& base, const FaceFrames& base_frames, const RosyField& field,
                       const SurfaceMesh& cover, const FaceFrames& cover_frames, const std::vector<int>& base_face,
                       const std::vector<int>& direction);

}  // namespace bcs
