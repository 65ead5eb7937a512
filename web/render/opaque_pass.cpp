#include "web/render/opaque_pass.h"

namespace bcs::web {

OpaquePass::OpaquePass() : program_("surface.vert.glsl", "surface.frag.glsl") {}

void OpaquePass::draw(const std::vector<SurfaceLayer>& layers, const FrameView& view,
                      const SurfaceStyle& style) const {
  set_opaque_depth_state();
  program_.use();
  draw_surface_layers(program_, layers, view, style);
}

}  // namespace bcs::web
