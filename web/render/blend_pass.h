#pragma once
// Translucent surfaces by plain alpha blending: depth test on, depth writes off, layers in
// the order given (callers sort them back to front when they want the better guess). The
// result depends on that order; it is the fallback where dual depth peeling is unsupported.
#include <vector>

#include "web/render/render_layer.h"

namespace bcs::web {

class BlendPass {
 public:
  BlendPass();
  // Draws over what framebuffer 0 holds (cleared background).
  void draw(const std::vector<SurfaceLayer>& layers, const FrameView& view, const SurfaceStyle& style) const;

 private:
  GlProgram program_;
};

// Layers ordered farthest first by the distance of their bounding sphere centre to the eye.
std::vector<SurfaceLayer> sorted_back_to_front(std::vector<SurfaceLayer> layers, const FrameView& view);

}  // namespace bcs::web
