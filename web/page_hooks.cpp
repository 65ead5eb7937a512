#include "web/page_hooks.h"

#include <emscripten/emscripten.h>

EM_JS(void, bcs_js_frame_drawn, (int frames), {
  if (Module['onFrameDrawn']) Module['onFrameDrawn'](frames);
});

EM_JS(void, bcs_js_app_error, (const char* message), {
  const text = UTF8ToString(message);
  if (Module['onAppError']) Module['onAppError'](text);
  else console.error(text);
});

namespace bcs::web {

void notify_frame_drawn(int frames) { bcs_js_frame_drawn(frames); }
void notify_error(const std::string& message) { bcs_js_app_error(message.c_str()); }

}  // namespace bcs::web
