#include "web/render/opaque_pass.h"

namespace bcs::web {

OpaquePass::OpaquePass() : program_("surface.vert.glsl", "surface.frag.glsl") {}

void OpaquePass::draw(const std::vector<SurfaceLayer>& layers, const FrameView& view,
                      const SurfaceStyle& style) const {
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);
  program_.use();
  for (const auto& layer : layers) {
    if (!layer.mesh) continue;
    set_surface_uniforms(program_, view, layer, style);
    layer.mesh->draw();
  }
}

}  // namespace bcs::web
