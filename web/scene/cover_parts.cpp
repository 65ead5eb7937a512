#include "web/scene/cover_parts.h"

namespace bcs::web {

std::optional<CoverPart> cover_face_part(const RealizationStage& r, int cf) {
  const BranchedCover& c = r.cover->cover;
  if (cf < 0 || cf >= c.mesh.num_faces()) return std::nullopt;
  CoverPart p;
  p.cover_face = cf;
  p.layer = cf / c.base_faces;
  if (r.tubes && cf < static_cast<int>(r.tubes->face_part.size())) {
    p.part = r.tubes->face_part[cf];
    p.component = r.tubes->face_component[cf];
    p.layer = r.tubes->face_layer[cf];
  }
  return p;
}

std::vector<int> part_faces(const RealizationStage& r, RealizedPart part, int layer, int component) {
  std::vector<int> out;
  for (int cf = 0; cf < r.cover->cover.mesh.num_faces(); ++cf) {
    const CoverPart p = *cover_face_part(r, cf);
    if (p.part == part && (layer < 0 || p.layer == layer) && (component < 0 || p.component == component)) out.push_back(cf);
  }
  return out;
}

}  // namespace bcs::web
