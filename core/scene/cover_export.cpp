#include "core/scene/cover_export.h"

#include "core/realize/layer_placement.h"
#include "core/scene/scene.h"

namespace bcs {

double layout_spacing_radii(RealizationMode mode, double explode) {
  return ((mode == RealizationMode::stacked ? 1.0 : 0.0) + explode) * kDefaultLayerSpacing;
}

TriangleSoup scene_cover_soup(const Scene& scene, CoverPositions positions) {
  const BranchedCover& cover = scene.cover().cover;
  TriangleSoup s;
  s.name = "cover";
  s.triangles = cover.mesh.triangles();
  if (positions == CoverPositions::exact) {
    s.positions = cover.mesh.positions();
    return s;
  }
  const SceneParams& p = scene.params();
  std::vector<LayerTransform> transforms = p.layer_transforms;  // a scene may keep more than N
  if (static_cast<int>(transforms.size()) > cover.N) transforms.resize(cover.N);
  const LayerPlacement placement =
      layer_placement(scene.cover_base(), cover.N, std::move(transforms), layout_spacing_radii(p.realization, p.explode));
  s.positions = placed_positions(cover, scene.cover_base(), placement);
  return s;
}

}  // namespace bcs
