#pragma once
// Where the drawn surfaces go (no GL): the arrangement of base and cover (side by side,
// overlaid, one of them) and the layer layout (colocated or stacked, explode, per-layer
// transforms) as one model matrix per drawn surface (id 0 = the base, 1 + l = cover layer l).
// Matrices move whole layers; they never rebuild a buffer. A realization that places cover
// vertices itself (core/realize) keeps only the arrangement's offset for its layers.
#include <vector>

#include <glm/glm.hpp>

#include "core/common/enum_names.h"
#include "core/realize/layer_transform.h"
#include "core/realize/realization.h"
#include "web/render/bounding_sphere.h"

namespace bcs::web {

enum class Arrangement { side_by_side, overlaid, base_only, cover_only };
inline constexpr EnumName<Arrangement> kArrangementNames[] = {{Arrangement::side_by_side, "side-by-side"},
                                                              {Arrangement::overlaid, "overlaid"},
                                                              {Arrangement::base_only, "base"},
                                                              {Arrangement::cover_only, "cover"}};

// The scene's layer layout (SceneParams: realization, explode, layer_transforms) as drawn: the
// sliders edit it live, SceneView::commit_layout stores it in the scene (one undo step).
struct LayerLayout {
  RealizationMode realization = RealizationMode::colocated;
  double explode = 0;
  std::vector<LayerTransform> transforms;
  // The realization places the cover's vertices itself (laplacian, tubes, a deformation or an
  // animation): the layers' matrices keep only the arrangement's offset.
  bool realized = false;
};

struct SceneLayout {
  Arrangement arrangement = Arrangement::side_by_side;
  LayerLayout layers;

  // Model matrix of drawn surface `id` for a base inside sphere `base` and a cover of `N`
  // layers. Side by side: the base left, the cover right along the screen's horizontal at the
  // default camera azimuth (camera.h's yaw 0.6), fixed in the world so orbiting does not move
  // them. Stacked and exploded layers are spread along z about the cover's centre; a layer's
  // transform turns and scales it about the base's centre.
  glm::mat4 model(int id, const BoundingSphere& base, int N) const;
  // A sphere around the base and every layer as placed.
  BoundingSphere bounds(const BoundingSphere& base, int N) const;
  // Which surfaces are drawn; before the construction has replicated the layers
  // (`cover_built` false) only the base, whatever the arrangement.
  bool base_drawn(bool cover_built) const { return arrangement != Arrangement::cover_only || !cover_built; }
  bool cover_drawn(bool cover_built) const { return arrangement != Arrangement::base_only && cover_built; }
};

}  // namespace bcs::web
