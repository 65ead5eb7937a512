#pragma once
// The WebGL2 context on the page's canvas and the canvas's drawing-buffer size, kept equal
// to its CSS size times devicePixelRatio (sharp on high-DPI screens, follows layout changes).
#include <string>

namespace bcs::web {

struct CanvasSize {
  float css_width = 1, css_height = 1;  // CSS pixels
  float pixel_ratio = 1;                // devicePixelRatio
  int width = 1, height = 1;            // drawing buffer (framebuffer) pixels
  bool operator==(const CanvasSize&) const = default;
};

class GlContext {
 public:
  // Throws bcs::Error (a message for the user) when the browser cannot give WebGL2.
  explicit GlContext(const char* canvas_selector);
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  // Resizes the drawing buffer when the CSS size or the pixel ratio changed.
  CanvasSize sync_size();
  // After the browser restored a lost context (webglcontextrestored): the same context
  // object, but its extensions must be enabled again (objects made before are gone).
  void restored();
  const CanvasSize& size() const { return size_; }

  bool float_render_targets() const { return float_targets_; }  // EXT_color_buffer_float
  bool float_blending() const { return float_blend_; }          // EXT_float_blend
  const std::string& renderer() const { return renderer_; }     // GL_RENDERER
  const std::string& version() const { return version_; }       // GL_VERSION

 private:
  void enable_extensions();  // the float-target extensions, unless the page turned them off

  std::string selector_;
  int handle_ = 0;
  CanvasSize size_;
  bool float_targets_ = false;
  bool float_blend_ = false;
  std::string renderer_, version_;
};

}  // namespace bcs::web
