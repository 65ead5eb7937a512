#include "core/scene/cover_export.h"

#include "core/scene/scene.h"

namespace bcs {

TriangleSoup scene_cover_soup(const Scene& scene, CoverPositions positions) {
  TriangleSoup s;
  s.name = "cover";
  if (positions == CoverPositions::exact) {
    const SurfaceMesh& m = scene.cover().cover.mesh;
    s.positions = m.positions();
    s.triangles = m.triangles();
    return s;
  }
  const RealizationStage& r = scene.realization();
  s.positions = r.positions();
  s.triangles = r.cover->cover.mesh.triangles();
  return s;
}

}  // namespace bcs
