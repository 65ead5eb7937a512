#include "web/render/blend_pass.h"

#include <algorithm>

namespace bcs::web {

BlendPass::BlendPass() : program_("surface.vert.glsl", "surface.frag.glsl") {}

void BlendPass::draw(const std::vector<SurfaceLayer>& layers, const FrameView& view, const SurfaceStyle& style) const {
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDepthMask(GL_FALSE);
  glDisable(GL_CULL_FACE);
  glEnable(GL_BLEND);
  glBlendEquation(GL_FUNC_ADD);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
  program_.use();
  draw_surface_layers(program_, layers, view, style);
  glDisable(GL_BLEND);
  glDepthMask(GL_TRUE);
}

std::vector<SurfaceLayer> sorted_back_to_front(std::vector<SurfaceLayer> layers, const FrameView& view) {
  auto depth = [&](const SurfaceLayer& l) {
    const glm::vec3 c = l.mesh ? l.mesh->bounds().centre : glm::vec3(0);
    return (view.view * l.model * glm::vec4(c, 1.0f)).z;  // more negative = farther
  };
  std::stable_sort(layers.begin(), layers.end(), [&](const SurfaceLayer& a, const SurfaceLayer& b) {
    return depth(a) < depth(b);
  });
  return layers;
}

}  // namespace bcs::web
