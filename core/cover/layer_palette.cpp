#include "core/cover/layer_palette.h"

namespace bcs {

std::vector<Rgb> cover_face_colours(const BranchedCover& cover) {
  std::vector<Rgb> out(cover.mesh.num_faces());
  for (int cf = 0; cf < cover.mesh.num_faces(); ++cf) out[cf] = layer_colour(cover.layer(cf));
  return out;
}

}  // namespace bcs
