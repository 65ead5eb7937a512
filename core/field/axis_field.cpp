#include "core/field/axis_field.h"

#include "core/common/error.h"
#include "core/mesh/geometry.h"

namespace bcs {

RosyField axis_field(const SurfaceMesh& mesh, const FaceFrames& frames, AxisFieldKind kind, int N,
                     const Vec3& axis, const Vec3& centre) {
  check_rosy_n(N);
  if (!axis.allFinite() || axis.norm() == 0) throw FieldError("the field's axis must be a non-zero finite vector");
  const Vec3 a = axis.normalized();
  RosyField field{N, std::vector<double>(mesh.num_faces())};
  for (int f = 0; f < mesh.num_faces(); ++f) {
    const Vec3 d = kind == AxisFieldKind::parallels ? Vec3(a.cross(face_centroid(mesh, f) - centre)) : a;
    field.angle[f] = tangent_angle(frames, f, d);  // atan2(0, 0) = 0 on the axis
  }
  return field;
}

}  // namespace bcs
