#pragma once
// Reference fields about an axis (for tests and demos where the field must be known exactly):
// `parallels` runs along the circles around the axis (direction axis x (p - centre)), and
// `meridians` along the planes through the axis (the axis projected onto the face plane).
// On a sphere centred on the axis these are its parallels and meridians; both vanish where
// the axis pierces the surface (the poles: index +1 each), where a face gets angle 0.
// Evaluated at face centroids; angles in each face's frame (face_frames.h), N directions.
#include "core/field/rosy_field.h"

namespace bcs {

enum class AxisFieldKind { parallels, meridians };

// Throws FieldError for a bad N (check_rosy_n) or a zero / non-finite axis.
RosyField axis_field(const SurfaceMesh& mesh, const FaceFrames& frames, AxisFieldKind kind, int N,
                     const Vec3& axis = Vec3(0, 0, 1), const Vec3& centre = Vec3(0, 0, 0));

}  // namespace bcs
