#include "core/realize/realized_field.h"

#include <string>

#include "core/common/error.h"
#include "core/cover/lifted_field.h"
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
  return lifted_field(base, face_frames(base), field, realized, face_frames(realized), cover_face_base_faces(cover),
                      cover_face_directions(cover));
}

std::vector<int> realized_lifted_indices(const BranchedCover& cover, const SurfaceMesh& base, const RosyField& field,
                                         const SurfaceMesh& realized) {
  const RosyField lifted = realized_lifted_field(cover, base, field, realized);
  const std::vector<double> transport = edge_transport(realized, face_frames(realized));
  return vertex_index_k(realized, principal_matching(realized, transport, lifted), angle_defects(realized));
}

}  // namespace bcs
