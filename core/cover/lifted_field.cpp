#include "core/cover/lifted_field.h"

namespace bcs {

Vec3 push_forward(const std::array<Vec3, 3>& from, const std::array<Vec3, 3>& to, const Vec3& v) {
  // Solve v = x e1 + y e2 in the least-squares sense (exact for v in the plane) with the Gram matrix.
  const Vec3 e1 = from[1] - from[0], e2 = from[2] - from[0];
  const double g11 = e1.dot(e1), g12 = e1.dot(e2), g22 = e2.dot(e2), det = g11 * g22 - g12 * g12;
  const double x = (g22 * e1.dot(v) - g12 * e2.dot(v)) / det, y = (g11 * e2.dot(v) - g12 * e1.dot(v)) / det;
  return x * (to[1] - to[0]) + y * (to[2] - to[0]);
}

RosyField lifted_field(const SurfaceMesh& base, const FaceFrames& base_frames, const RosyField& field,
                       const SurfaceMesh& cover, const FaceFrames& cover_frames, const std::vector<int>& base_face,
                       const std::vector<int>& direction) {
  const auto corners = [](const SurfaceMesh& m, int f) {
    const auto& t = m.triangle(f);
    return std::array<Vec3, 3>{m.position(t[0]), m.position(t[1]), m.position(t[2])};
  };
  RosyField lifted{1, std::vector<double>(cover.num_faces())};
  for (int cf = 0; cf < cover.num_faces(); ++cf) {
    const int f = base_face[cf];
    const Vec3 v = rosy_direction(base_frames, field, f, direction[cf]);
    lifted.angle[cf] = tangent_angle(cover_frames, cf, push_forward(corners(base, f), corners(cover, cf), v));
  }
  return lifted;
}

}  // namespace bcs
