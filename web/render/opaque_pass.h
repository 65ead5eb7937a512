#pragma once
// Opaque surfaces with the depth test: shaders/surface.vert.glsl + surface.frag.glsl.
#include <vector>

#include "web/render/render_layer.h"

namespace bcs::web {

class OpaquePass {
 public:
  OpaquePass();  // compiles its program; needs a current context
  // Draws into the bound framebuffer (depth test on, both faces: surfaces are two-sided).
  void draw(const std::vector<SurfaceLayer>& layers, const FrameView& view, const SurfaceStyle& style) const;

 private:
  GlProgram program_;
};

}  // namespace bcs::web
