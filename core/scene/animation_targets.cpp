#include "core/scene/animation_targets.h"

#include <limits>
#include <string>

#include "core/animate/ramification_inflation.h"
#include "core/common/error.h"

namespace bcs {

namespace {

Vec3 face_centroid(const SurfaceMesh& mesh, const std::vector<Vec3>& positions, int face) {
  if (face < 0 || face >= mesh.num_faces())
    throw CoverError("cover face " + std::to_string(face) + " does not exist (the cover has " +
                     std::to_string(mesh.num_faces()) + " faces)");
  const auto& t = mesh.triangle(face);
  return (positions[t[0]] + positions[t[1]] + positions[t[2]]) / 3;
}

}  // namespace

int ramification_point_near(const BranchedCover& cover, const std::vector<Vec3>& positions, int face) {
  const Vec3 c = face_centroid(cover.mesh, positions, face);
  int best = -1;
  double nearest = std::numeric_limits<double>::infinity();
  for (int v : ramification_points(cover)) {
    const double d = (positions[v] - c).squaredNorm();
    if (d < nearest) nearest = d, best = v;
  }
  return best;
}

int handle_loop_near(const SurfaceMesh& cover_mesh, const std::vector<std::vector<int>>& loops,
                     const std::vector<Vec3>& positions, int face) {
  const Vec3 c = face_centroid(cover_mesh, positions, face);
  // A loop along an edge of the face itself first: layers drawn on top of each other put
  // other sheets' loops at the same places (on a colocated cover, deck images of a loop).
  for (int i = 0; i < static_cast<int>(loops.size()); ++i)
    for (int h : loops[i])
      if (SurfaceMesh::face_of(h) == face || (cover_mesh.twin(h) >= 0 && SurfaceMesh::face_of(cover_mesh.twin(h)) == face))
        return i;
  int best = -1;
  double nearest = std::numeric_limits<double>::infinity();
  for (int i = 0; i < static_cast<int>(loops.size()); ++i)
    for (int h : loops[i]) {
      const double d = (0.5 * (positions[cover_mesh.tail(h)] + positions[cover_mesh.head(h)]) - c).squaredNorm();
      if (d < nearest) nearest = d, best = i;
    }
  return best;
}

}  // namespace bcs
