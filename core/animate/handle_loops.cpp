#include "core/animate/handle_loops.h"

#include "core/animate/region_patch.h"
#include "core/mesh/homology.h"
#include "core/mesh/topology.h"

namespace bcs {

std::vector<std::vector<int>> cover_handle_loops(const BranchedCover& cover, const SurfaceMesh& base) {
  int count = 0;
  const std::vector<int> component = face_components(cover.mesh, &count);
  std::vector<std::vector<int>> faces(count);
  for (int f = 0; f < cover.mesh.num_faces(); ++f) faces[component[f]].push_back(f);
  std::vector<std::vector<int>> loops;
  for (const std::vector<int>& part : faces) {
    const RegionPatch patch = region_patch(cover, base, part);
    for (const std::vector<int>& loop : homology_generators(patch.mesh).primal_loops) {
      std::vector<int> on_cover;
      for (int h : loop) on_cover.push_back(3 * patch.face[SurfaceMesh::face_of(h)] + SurfaceMesh::corner_of(h));
      loops.push_back(std::move(on_cover));
    }
  }
  return loops;
}

std::vector<int> loop_vertices(const SurfaceMesh& mesh, const std::vector<int>& loop) {
  std::vector<int> out;
  out.reserve(loop.size());
  for (int h : loop) out.push_back(mesh.tail(h));
  return out;
}

}  // namespace bcs
