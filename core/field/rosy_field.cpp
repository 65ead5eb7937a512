#include "core/field/rosy_field.h"

#include <cmath>
#include <numbers>
#include <string>

#include "core/common/error.h"

namespace bcs {

void check_rosy_n(int N) {
  if (N < 1) throw FieldError("N = " + std::to_string(N) + " is not a symmetry order: N must be 1 or more");
  if (N > kMaxRosyN)
    throw FieldError("N = " + std::to_string(N) + " is too large: at most " + std::to_string(kMaxRosyN) +
                     " directions per face are supported");
}

Vec3 rosy_direction(const FaceFrames& frames, const RosyField& field, int f, int j) {
  return tangent_vector(frames, f, field.angle[f] + 2 * std::numbers::pi * j / field.N);
}

std::vector<Vec3> rosy_vectors(const FaceFrames& frames, const RosyField& field) {
  std::vector<Vec3> v(field.angle.size());
  for (size_t f = 0; f < v.size(); ++f) v[f] = tangent_vector(frames, static_cast<int>(f), field.angle[f]);
  return v;
}

RosyField rosy_from_vectors(const FaceFrames& frames, int N, const std::vector<Vec3>& vectors) {
  check_rosy_n(N);
  if (vectors.size() != frames.e1.size())
    throw FieldError("field has " + std::to_string(vectors.size()) + " vectors but the mesh has " +
                     std::to_string(frames.e1.size()) + " faces");
  RosyField field{N, std::vector<double>(vectors.size())};
  for (size_t f = 0; f < vectors.size(); ++f) {
    const Vec3& v = vectors[f];
    if (!v.allFinite()) throw FieldError("field vector of face " + std::to_string(f) + " is not a finite number");
    const double x = v.dot(frames.e1[f]), y = v.dot(frames.e2[f]);
    const double len = v.norm();
    if (len == 0 || std::hypot(x, y) <= 1e-12 * len)
      throw FieldError("field vector of face " + std::to_string(f) +
                       " is zero or normal to the face: every face needs a tangent direction");
    field.angle[f] = std::atan2(y, x);
  }
  return field;
}

}  // namespace bcs
