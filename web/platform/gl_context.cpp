#include "web/platform/gl_context.h"

#include <GLES3/gl3.h>
#include <emscripten/html5.h>

#include <algorithm>
#include <cmath>

#include "core/common/error.h"
#include "web/platform/page_hooks.h"

namespace bcs::web {

GlContext::GlContext(const char* canvas_selector) : selector_(canvas_selector) {
  EmscriptenWebGLContextAttributes a;
  emscripten_webgl_init_context_attributes(&a);
  a.majorVersion = 2;
  a.minorVersion = 0;
  a.alpha = false;  // the page behind never shows through the 3D view
  a.depth = true;
  a.stencil = false;
  a.antialias = true;
  a.premultipliedAlpha = true;
  a.preserveDrawingBuffer = false;
  const EMSCRIPTEN_WEBGL_CONTEXT_HANDLE h = emscripten_webgl_create_context(selector_.c_str(), &a);
  if (h <= 0)
    throw Error("this browser cannot give the page a WebGL2 context: update the browser or enable "
                "hardware acceleration");
  handle_ = static_cast<int>(h);
  emscripten_webgl_make_context_current(h);
  enable_extensions();
  auto str = [](GLenum e) { const auto* s = reinterpret_cast<const char*>(glGetString(e)); return std::string(s ? s : ""); };
  renderer_ = str(GL_RENDERER);
  version_ = str(GL_VERSION);
  sync_size();
}

void GlContext::enable_extensions() {
  // The page may turn float targets off (bcsOptions.floatTargets = false) to try the fallback.
  if (page_option("floatTargets", true)) {
    float_targets_ = emscripten_webgl_enable_extension(handle_, "EXT_color_buffer_float");
    float_blend_ = emscripten_webgl_enable_extension(handle_, "EXT_float_blend");
  }
}

void GlContext::restored() {
  emscripten_webgl_make_context_current(handle_);
  enable_extensions();
}

GlContext::~GlContext() {
  if (handle_ > 0) emscripten_webgl_destroy_context(handle_);
}

CanvasSize GlContext::sync_size() {
  CanvasSize s;
  double w = 1, h = 1;
  emscripten_get_element_css_size(selector_.c_str(), &w, &h);
  s.css_width = static_cast<float>(std::max(w, 1.0));
  s.css_height = static_cast<float>(std::max(h, 1.0));
  s.pixel_ratio = static_cast<float>(std::clamp(emscripten_get_device_pixel_ratio(), 0.5, 4.0));
  s.width = std::max(1, static_cast<int>(std::lround(s.css_width * s.pixel_ratio)));
  s.height = std::max(1, static_cast<int>(std::lround(s.css_height * s.pixel_ratio)));
  if (!(s == size_)) {
    int cw = 0, ch = 0;
    emscripten_get_canvas_element_size(selector_.c_str(), &cw, &ch);
    if (cw != s.width || ch != s.height) emscripten_set_canvas_element_size(selector_.c_str(), s.width, s.height);
    size_ = s;
  }
  return size_;
}

}  // namespace bcs::web
