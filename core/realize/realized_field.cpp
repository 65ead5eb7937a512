#include "core/realize/realized_field.h"

#include <string>

#include "core/common/error.h"
#include "core/field/face_frames.h"
#include "core/field/matching.h"
#include "core/field/singularities.h"
#include "core/field/transport.h"
#include "core/mesh/geometry.h"

namespace bcs {

RosyField realized_lifted_field(const BranchedCover& cover, const SurfaceMesh& base, const RosyField& field,
                                const SurfaceMesh& realized) {
  if (realized.num_faces() != cover.mesh.num_faces())
    throw InternalError("realized_lifted_field: the realization has " + std::to_string(realized.num_faces()) +
                        " faces, the cover " + std::to_string(cover.mesh.num_faces()));
  const FaceFrames base_frames = face_frames(base), frames = face_frames(realized);
  RosyField lifted{1, std::vector<double>(realized.num_faces())};
  for (int cf = 0; cf < realized.num_faces(); ++cf) {
    const int f = cover.base_face(cf);
    const auto &bt = base.triangle(f), &rt = realized.triangle(cf);
    // v = a e1 + b e2 on the base face (corner i over corner i), then the same a, b on the realization.
    const Vec3 v = rosy_direction(base_frames, field, f, cover.direction(cf));
    const Vec3 e1 = base.position(bt[1]) - base.position(bt[0]), e2 = base.position(bt[2]) - base.position(bt[0]);
    const double g11 = e1.dot(e1), g12 = e1.dot(e2), g22 = e2.dot(e2), det = g11 * g22 - g12 * g12;
    const double a = (g22 * e1.dot(v) - g12 * e2.dot(v)) / det, b = (g11 * e2.dot(v) - g12 * e1.dot(v)) / det;
    const Vec3 w = a * (realized.position(rt[1]) - realized.position(rt[0])) + b * (realized.position(rt[2]) - realized.position(rt[0]));
    lifted.angle[cf] = tangent_angle(frames, cf, w);
  }
  return lifted;
}

std::vector<int> realized_lifted_indices(const BranchedCover& cover, const SurfaceMesh& base, const RosyField& field,
                                         const SurfaceMesh& realized) {
  const RosyField lifted = realized_lifted_field(cover, base, field, realized);
  const std::vector<double> transport = edge_transport(realized, face_frames(realized));
  return vertex_index_k(realized, principal_matching(realized, transport, lifted), angle_defects(realized));
}

}  // namespace bcs
