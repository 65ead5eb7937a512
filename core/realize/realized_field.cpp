#include "core/realize/realized_field.h"

#include <limits>
#include <string>

#include "core/common/error.h"
#include "core/common/parts_within_budget.h"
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
  SteppedLiftedIndices parts(cover, base, field, realized);
  parts.step(std::numeric_limits<double>::infinity());
  return parts.indices();
}

SteppedLiftedIndices::SteppedLiftedIndices(const BranchedCover& cover, const SurfaceMesh& base, const RosyField& field,
                                           const SurfaceMesh& realized)
    : cover_(cover), base_(base), field_(field), realized_(realized) {
  if (realized.num_faces() != cover.mesh.num_faces())
    throw InternalError("realized_lifted_indices: the realization has " + std::to_string(realized.num_faces()) +
                        " faces, the cover " + std::to_string(cover.mesh.num_faces()));
}

bool SteppedLiftedIndices::step(double budget_ms) {
  // Instructions per part at 160k cover triangles (millions): 50, 90, 95, 137, 68.
  static constexpr double kCost[] = {50, 90, 95, 137, 68};
  part_ = static_cast<Part>(run_parts_within(static_cast<int>(part_), kCost, budget_ms, [&](int p) { run(static_cast<Part>(p)); }));
  return done();
}

void SteppedLiftedIndices::run(Part part) {
  switch (part) {
    case Part::frames:
      base_frames_ = face_frames(base_);
      frames_ = face_frames(realized_);
      break;
    case Part::field:
      lifted_ = lifted_field(base_, base_frames_, field_, realized_, frames_, cover_face_base_faces(cover_),
                             cover_face_directions(cover_));
      base_frames_ = {};
      break;
    case Part::transport:
      transport_ = edge_transport(realized_, frames_);
      frames_ = {};
      break;
    case Part::defects:
      defects_ = angle_defects(realized_);
      break;
    case Part::index:
      indices_ = vertex_index_k(realized_, principal_matching(realized_, transport_, lifted_), defects_);
      transport_ = {}, defects_ = {};
      break;
    case Part::done: break;
  }
}

const char* SteppedLiftedIndices::next_part() const {
  switch (part_) {
    case Part::frames: return "the frames";
    case Part::field: return "the lifted field";
    case Part::transport: return "the transport";
    case Part::defects: return "the angle defects";
    case Part::index: return "the matching";
    case Part::done: break;
  }
  return "done";
}

}  // namespace bcs
