#pragma once
// A tangent frame per face: e1 along the face's first halfedge (corner 0 -> 1), n the unit
// normal (right-hand rule with the vertex order), e2 = n x e1. Angles of tangent vectors in
// a face are measured from e1 towards e2 (counter-clockwise about n), in radians.
#include <vector>

#include "core/mesh/surface_mesh.h"

namespace bcs {

struct FaceFrames {
  std::vector<Vec3> e1, e2, normal;
};

// Throws MeshError for a degenerate (zero-area) face: it has no tangent plane.
FaceFrames face_frames(const SurfaceMesh& mesh);

// Angle of a 3D vector's projection onto face f's plane (radians, atan2 range).
double tangent_angle(const FaceFrames& frames, int f, const Vec3& v);
// The unit tangent vector of face f at the given angle.
Vec3 tangent_vector(const FaceFrames& frames, int f, double angle);

}  // namespace bcs
