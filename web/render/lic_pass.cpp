#include "web/render/lic_pass.h"

#include <algorithm>
#include <cmath>

namespace bcs::web {

namespace {
constexpr float kNoiseCellPixels = 1.5f;  // finer aliases, coarser blurs the streaks

// Object-space noise frequency giving cells of about kNoiseCellPixels at the layer's centre.
float noise_frequency(const BoundingSphere& b, const glm::mat4& model, const FrameView& view) {
  const glm::vec4 c = view.view * model * glm::vec4(b.centre, 1.0f);
  const float depth = std::max(-c.z, 1e-3f * b.radius);
  const float world_per_object = glm::length(glm::vec3(model[0]));
  const float pixels_per_world = 0.5f * static_cast<float>(view.height) * view.proj[1][1] / depth;
  return pixels_per_world * world_per_object / kNoiseCellPixels;
}
}  // namespace

LicPass::LicPass()
    : gbuffer_("lic_gbuffer.vert.glsl", "lic_gbuffer.frag.glsl"),
      convolve_("fullscreen.vert.glsl", "lic_convolve.frag.glsl"),
      composite_("surface.vert.glsl", "lic_surface.frag.glsl") {}

void LicPass::resize(int w, int h) {
  if (w == width_ && h == height_) return;
  basis_ = make_texture_2d(GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, w, h);
  noise_ = make_texture_2d(GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, w, h);
  glBindTexture(GL_TEXTURE_2D, noise_.id());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glBindTexture(GL_TEXTURE_2D, 0);
  depth_ = make_texture_2d(GL_DEPTH_COMPONENT24, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, w, h);
  gbuffer_fb_ = make_framebuffer({basis_.id(), noise_.id()}, depth_.id());
  lic_ = make_texture_2d(GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, w, h);
  lic_fb_ = make_framebuffer({lic_.id()});
  width_ = w;
  height_ = h;
}

void LicPass::draw(const std::vector<LicLayer>& layers, const FrameView& view, const SurfaceStyle& style,
                   const LicParams& params) {
  resize(view.width, view.height);
  glViewport(0, 0, view.width, view.height);
  glDisable(GL_BLEND);
  glDisable(GL_CULL_FACE);

  // 1. G-buffer.
  glBindFramebuffer(GL_FRAMEBUFFER, gbuffer_fb_.id());
  const float zero[4] = {0, 0, 0, 0}, no_frame[4] = {0.5f, 0.5f, 0.5f, 0.5f};  // encodes (0, 0, 0, 0)
  glClearBufferfv(GL_COLOR, 0, no_frame);
  glClearBufferfv(GL_COLOR, 1, zero);
  const float far = 1.0f;
  glClearBufferfv(GL_DEPTH, 0, &far);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  gbuffer_.use();
  gbuffer_.set("u_proj", view.proj);
  gbuffer_.set("u_viewport", glm::vec2(view.width, view.height));
  for (size_t i = 0; i < layers.size(); ++i) {
    const LicLayer& layer = layers[i];
    gbuffer_.set("u_model_view", view.view * layer.model);
    gbuffer_.set("u_sheet", static_cast<float>(i % 255 + 1) / 255.0f);
    if (layer.mesh) {
      gbuffer_.set("u_noise_freq", noise_frequency(layer.mesh->bounds(), layer.model, view));
      gbuffer_.set("u_n", static_cast<float>(layer.mesh->N()));
      layer.mesh->draw();
    } else if (layer.plain) {
      // No u, w attributes: they read as zero, a frame the convolution leaves at the mean.
      gbuffer_.set("u_noise_freq", 0.0f);
      gbuffer_.set("u_n", 1.0f);
      layer.plain->draw();
    }
  }

  // 2. Convolution along the streamlines.
  glDisable(GL_DEPTH_TEST);
  glDepthMask(GL_FALSE);
  glBindFramebuffer(GL_FRAMEBUFFER, lic_fb_.id());
  convolve_.use();
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, basis_.id());
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, noise_.id());
  glActiveTexture(GL_TEXTURE2);
  glBindTexture(GL_TEXTURE_2D, depth_.id());
  convolve_.set("u_basis", 0);
  convolve_.set("u_noise", 1);
  convolve_.set("u_depth", 2);
  convolve_.set("u_proj_z", glm::vec2(view.proj[2][2], view.proj[3][2]));
  // A surface seen at 1 degree from edge-on changes its distance by ~5% per pixel: anything
  // steeper is taken for a jump to another part of the surface.
  convolve_.set("u_depth_jump", 0.05f * view.pixel_ratio);
  const float step = view.pixel_ratio;  // one CSS pixel
  convolve_.set("u_steps", std::max(1, static_cast<int>(std::lround(params.half_length))));
  convolve_.set("u_step", step);
  convolve_.set("u_period", std::max(params.period, 2.0f) * view.pixel_ratio);
  convolve_.set("u_phase", params.phase);
  convolve_.set("u_contrast", params.contrast);
  convolve_.set("u_max_families", std::max(1, params.max_families));
  draw_fullscreen_triangle();

  // 3. Composite into the canvas.
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glEnable(GL_DEPTH_TEST);
  glDepthMask(GL_TRUE);
  composite_.use();
  glActiveTexture(GL_TEXTURE2);
  glBindTexture(GL_TEXTURE_2D, 0);
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, 0);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, lic_.id());
  composite_.set("u_lic", 0);
  for (const auto& layer : layers) {
    SurfaceLayer s;
    s.model = layer.model;
    s.colour = layer.colour;
    set_surface_uniforms(composite_, view, s, style);
    composite_.set("u_lic_strength", layer.mesh ? std::clamp(params.strength, 0.0f, 1.0f) : 0.0f);
    if (layer.mesh) layer.mesh->draw();
    else if (layer.plain) layer.plain->draw();
  }
  glBindTexture(GL_TEXTURE_2D, 0);
}

}  // namespace bcs::web
