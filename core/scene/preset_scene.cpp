#include "core/scene/preset_scene.h"

#include "core/mesh/primitives.h"
#include "core/realize/realization_presets.h"

namespace bcs {

SceneParams preset_scene_params(const std::string& name, int faces) {
  RealizationPreset preset = realization_preset(name);
  if (faces > 0) preset.faces = faces;
  const PresetField field = preset_field(preset);  // the holonomies the tubes need, and the groups
  SceneParams p;
  p.mesh = {MeshSourceKind::primitive, preset.primitive, preset.faces, nullptr, {}};
  p.N = preset.N;
  p.field_mode = FieldMode::prescribed;
  p.singularities = normalized(preset_singularities(preset, SurfaceMesh::from_soup(make_primitive(preset.primitive, preset.faces))));
  p.holonomy.assign(field.holonomy.begin(), field.holonomy.end());
  p.realization = RealizationMode::tubes;
  p.tubes.groups = field.groups;
  return p;
}

}  // namespace bcs
