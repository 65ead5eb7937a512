#pragma once
// Lines and round point glyphs drawn over the surfaces (shaders/overlay.*.glsl): the scene's
// singularities, ramification points, cut graphs, generator loops and fiber highlights. Each
// batch has its own model matrix (the layer it belongs to). Depth-tested against the
// surfaces, lifted slightly towards the eye; colours are sRGB in [0,1], sizes CSS pixels.
#include <vector>

#include <glm/glm.hpp>

#include "web/render/render_layer.h"

namespace bcs::web {

struct OverlayVertex {
  glm::vec3 position;
  glm::vec4 colour;  // sRGB + alpha
  float size = 1;    // point diameter (CSS pixels); unused for lines
};

struct OverlayBatch {
  glm::mat4 model{1.0f};
  std::vector<OverlayVertex> lines;   // pairs: GL_LINES
  std::vector<OverlayVertex> points;  // GL_POINTS
};

class OverlayPass {
 public:
  OverlayPass();
  // `lift`: world units towards the eye (a fraction of the scene size).
  void draw(const std::vector<OverlayBatch>& batches, const FrameView& view, float lift);

 private:
  void upload_and_draw(const std::vector<OverlayVertex>& v, GLenum mode, float pixel_ratio);
  GlProgram program_;
  GlVertexArray vao_;
  GlBuffer vbo_;
};

}  // namespace bcs::web
