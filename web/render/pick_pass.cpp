#include "web/render/pick_pass.h"

namespace bcs::web {

PickPass::PickPass() : program_("surface.vert.glsl", "pick.frag.glsl") {}

PickHit PickPass::pick(const std::vector<SurfaceLayer>& layers, const FrameView& view, int x, int y) {
  if (x < 0 || y < 0 || x >= view.width || y >= view.height) return {};
  if (view.width != width_ || view.height != height_) {
    ids_ = make_texture_2d(GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, view.width, view.height);
    depth_ = make_texture_2d(GL_DEPTH_COMPONENT24, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, view.width, view.height);
    fb_ = make_framebuffer({ids_.id()}, depth_.id());
    width_ = view.width;
    height_ = view.height;
  }
  const int gl_y = view.height - 1 - y;
  glBindFramebuffer(GL_FRAMEBUFFER, fb_.id());
  glViewport(0, 0, view.width, view.height);
  glEnable(GL_SCISSOR_TEST);
  glScissor(x, gl_y, 1, 1);
  glClearColor(0, 0, 0, 0);
  glClearDepthf(1.0f);
  glDepthMask(GL_TRUE);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  set_opaque_depth_state();
  program_.use();
  draw_surface_layers(program_, layers, view, SurfaceStyle{}, [&](const SurfaceLayer& l) { program_.set("u_layer", l.id); });
  unsigned char px[4] = {0, 0, 0, 0};
  glReadPixels(x, gl_y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
  glDisable(GL_SCISSOR_TEST);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  const int id = px[0] | (px[1] << 8) | (px[2] << 16);
  if (id == 0 || px[3] == 0) return {};
  return {px[3] - 1, id - 1};
}

}  // namespace bcs::web
