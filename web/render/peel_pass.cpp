#include "web/render/peel_pass.h"

namespace bcs::web {

namespace {
constexpr float kEmptyDepth = -2.0f;  // matches EMPTY in shaders/peel_layer.frag.glsl
}

PeelPass::PeelPass(bool float_targets, bool float_blending) : supported_(float_targets && float_blending) {
  if (!supported_) return;
  init_ = GlProgram("surface.vert.glsl", "peel_init.frag.glsl");
  peel_ = GlProgram("surface.vert.glsl", "peel_layer.frag.glsl");
  blend_back_ = GlProgram("fullscreen.vert.glsl", "peel_blend_back.frag.glsl");
  final_ = GlProgram("fullscreen.vert.glsl", "peel_final.frag.glsl");
}

void PeelPass::resize(int w, int h) {
  if (w == width_ && h == height_) return;
  for (int i = 0; i < 2; ++i) {
    depth_[i] = make_texture_2d(GL_RG32F, GL_RG, GL_FLOAT, w, h);
    front_[i] = make_texture_2d(GL_RGBA16F, GL_RGBA, GL_HALF_FLOAT, w, h);
    back_[i] = make_texture_2d(GL_RGBA16F, GL_RGBA, GL_HALF_FLOAT, w, h);
    peel_fb_[i] = make_framebuffer({depth_[i].id(), front_[i].id(), back_[i].id()});
  }
  back_sum_ = make_texture_2d(GL_RGBA16F, GL_RGBA, GL_HALF_FLOAT, w, h);
  back_sum_fb_ = make_framebuffer({back_sum_.id()});
  width_ = w;
  height_ = h;
}

void PeelPass::draw(const std::vector<SurfaceLayer>& layers, const FrameView& view, const SurfaceStyle& style,
                    const glm::vec3& background, int peels) {
  resize(view.width, view.height);
  glViewport(0, 0, view.width, view.height);
  glDisable(GL_DEPTH_TEST);
  glDepthMask(GL_FALSE);
  glDisable(GL_CULL_FACE);
  const float empty_depth[4] = {kEmptyDepth, kEmptyDepth, 0, 0};
  const float zero[4] = {0, 0, 0, 0};
  auto draw_layers = [&](const GlProgram& program) { draw_surface_layers(program, layers, view, style); };

  // Peel 0: nearest and farthest depth of every pixel; front colour starts empty.
  glBindFramebuffer(GL_FRAMEBUFFER, peel_fb_[0].id());
  glClearBufferfv(GL_COLOR, 0, empty_depth);
  glClearBufferfv(GL_COLOR, 1, zero);
  glClearBufferfv(GL_COLOR, 2, zero);
  const GLenum depth_only[3] = {GL_COLOR_ATTACHMENT0, GL_NONE, GL_NONE};
  glDrawBuffers(3, depth_only);
  glEnable(GL_BLEND);
  glBlendEquation(GL_MAX);
  init_.use();
  draw_layers(init_);
  const GLenum all[3] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT2};
  glDrawBuffers(3, all);

  // The back layers are composited over the background, farthest first.
  const glm::vec3 bg = linear_from_srgb(background);
  glBindFramebuffer(GL_FRAMEBUFFER, back_sum_fb_.id());
  const float bg4[4] = {bg.x, bg.y, bg.z, 1.0f};
  glClearBufferfv(GL_COLOR, 0, bg4);

  int cur = 0;
  for (int p = 1; p <= peels; ++p) {
    const int prev = cur;
    cur = p % 2;
    glBindFramebuffer(GL_FRAMEBUFFER, peel_fb_[cur].id());
    glClearBufferfv(GL_COLOR, 0, empty_depth);
    glClearBufferfv(GL_COLOR, 1, zero);
    glClearBufferfv(GL_COLOR, 2, zero);
    glBlendEquation(GL_MAX);
    peel_.use();
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, depth_[prev].id());
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, front_[prev].id());
    peel_.set("u_depth", 0);
    peel_.set("u_front", 1);
    draw_layers(peel_);

    glBindFramebuffer(GL_FRAMEBUFFER, back_sum_fb_.id());
    glBlendEquation(GL_FUNC_ADD);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
    blend_back_.use();
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, back_[cur].id());
    blend_back_.set("u_back", 0);
    draw_fullscreen_triangle();
  }

  // Front layers over the composited back layers, into the canvas.
  glDisable(GL_BLEND);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  final_.use();
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, front_[cur].id());
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, back_sum_.id());
  final_.set("u_front", 0);
  final_.set("u_back_sum", 1);
  draw_fullscreen_triangle();
  for (int unit = 1; unit >= 0; --unit) {
    glActiveTexture(GL_TEXTURE0 + unit);
    glBindTexture(GL_TEXTURE_2D, 0);
  }
  glBlendFunc(GL_ONE, GL_ZERO);
  glDepthMask(GL_TRUE);
}

}  // namespace bcs::web
