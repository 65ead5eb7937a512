#include "web/render/render_layer.h"

#include <cmath>

namespace bcs::web {

glm::vec3 linear_from_srgb(const glm::vec3& c) {
  return {std::pow(c.x, 2.2f), std::pow(c.y, 2.2f), std::pow(c.z, 2.2f)};
}

void set_surface_uniforms(const GlProgram& p, const FrameView& view, const SurfaceLayer& layer,
                          const SurfaceStyle& style) {
  const glm::mat4 model_view = view.view * layer.model;
  p.set("u_model_view", model_view);
  p.set("u_proj", view.proj);
  p.set("u_normal_matrix", glm::transpose(glm::inverse(glm::mat3(model_view))));
  p.set("u_up_view", view.up_view);
  p.set("u_colour", linear_from_srgb(layer.colour));
  p.set("u_opacity", layer.opacity);
  p.set("u_highlight_face", layer.highlight_face);
  p.set("u_highlight_colour", linear_from_srgb(glm::vec3(0.80f, 0.47f, 0.65f)));  // Okabe-Ito reddish purple
  p.set("u_wireframe", style.wireframe ? 1 : 0);
  p.set("u_wire_width", style.wire_width * view.pixel_ratio);
  p.set("u_wire_colour", linear_from_srgb(style.wire_colour));
  p.set("u_silhouette", style.silhouette ? 1 : 0);
  p.set("u_silhouette_width", style.silhouette_width * view.pixel_ratio);
}

void draw_surface_layers(const GlProgram& program, const std::vector<SurfaceLayer>& layers, const FrameView& view,
                         const SurfaceStyle& style, const std::function<void(const SurfaceLayer&)>& per_layer) {
  for (const auto& layer : layers) {
    if (!layer.mesh) continue;
    set_surface_uniforms(program, view, layer, style);
    if (per_layer) per_layer(layer);
    layer.mesh->draw();
  }
}

void set_opaque_depth_state() {
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);
}

}  // namespace bcs::web
