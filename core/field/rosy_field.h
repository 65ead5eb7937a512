#pragma once
// A per-face N-RoSy field: one representative angle per face (radians, in the face's frame,
// face_frames.h); the N directions of face f are angle[f] + 2*pi*j/N, j = 0..N-1.
// N = 1 is an ordinary unit vector field.
#include <vector>

#include "core/field/face_frames.h"

namespace bcs {

struct RosyField {
  int N = 1;
  std::vector<double> angle;  // one per face
};

// Largest N accepted anywhere (a request above it gets a message, not an allocation).
constexpr int kMaxRosyN = 100000;
// Throws FieldError unless 1 <= N <= kMaxRosyN.
void check_rosy_n(int N);

// Direction j of face f as a unit 3D vector.
Vec3 rosy_direction(const FaceFrames& frames, const RosyField& field, int f, int j);
// Representative vectors (direction 0) per face.
std::vector<Vec3> rosy_vectors(const FaceFrames& frames, const RosyField& field);
// From one 3D vector per face: projected onto the face plane and normalised. Throws
// FieldError naming the face when a vector is zero, not finite, or normal to the face.
RosyField rosy_from_vectors(const FaceFrames& frames, int N, const std::vector<Vec3>& vectors);

}  // namespace bcs
