#pragma once
// Face picking: renders face id + 1 and layer id + 1 of every layer into an RGBA8 target
// (shaders/pick.frag.glsl), only for the one pixel asked about (scissor), and reads it back.
#include <vector>

#include "web/render/render_layer.h"

namespace bcs::web {

struct PickHit {
  int layer = -1;  // SurfaceLayer::id, -1 for nothing under the pixel
  int face = -1;
};

class PickPass {
 public:
  PickPass();
  // (x, y): framebuffer pixel, origin top-left (as the pointer reports it).
  PickHit pick(const std::vector<SurfaceLayer>& layers, const FrameView& view, int x, int y);

 private:
  GlProgram program_;
  int width_ = 0, height_ = 0;
  GlTexture ids_, depth_;
  GlFramebuffer fb_;
};

}  // namespace bcs::web
