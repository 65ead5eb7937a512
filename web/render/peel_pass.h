#pragma once
// Translucent surfaces by dual depth peeling (Bavoil & Myers 2008): each peel composites the
// nearest and the farthest remaining layer of every pixel, so `peels` peels show up to
// 2 x peels layers exactly, whatever order the layers are submitted in (layers beyond that
// are dropped). Needs float render targets with blending (EXT_color_buffer_float and
// EXT_float_blend); `supported()` says whether this browser has them (else use BlendPass).
#include <vector>

#include "web/render/render_layer.h"

namespace bcs::web {

class PeelPass {
 public:
  // The programs are compiled on the first draw, not before the app's first frame.
  PeelPass(bool float_targets, bool float_blending);

  bool supported() const { return supported_; }
  // Draws the layers over `background` (sRGB) into framebuffer 0, full viewport.
  void draw(const std::vector<SurfaceLayer>& layers, const FrameView& view, const SurfaceStyle& style,
            const glm::vec3& background, int peels);

 private:
  void resize(int width, int height);

  bool supported_ = false, compiled_ = false;
  GlProgram init_, peel_, blend_back_, final_;
  int width_ = 0, height_ = 0;
  GlTexture depth_[2], front_[2], back_[2], back_sum_;
  GlFramebuffer peel_fb_[2], back_sum_fb_;
};

}  // namespace bcs::web
