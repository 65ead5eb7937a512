#include "web/platform/page_hooks.h"

#include <emscripten/emscripten.h>

EM_JS(void, bcs_js_frame_drawn, (int frames), {
  if (Module['onFrameDrawn']) Module['onFrameDrawn'](frames);
});

EM_JS(void, bcs_js_app_error, (const char* message), {
  const text = UTF8ToString(message);
  if (Module['onAppError']) Module['onAppError'](text);
  else console.error(text);
});

EM_JS(int, bcs_js_option, (const char* name, int fallback), {
  const options = Module['bcsOptions'] || {};
  const value = options[UTF8ToString(name)];
  return typeof value === 'boolean' ? (value ? 1 : 0) : fallback;
});

namespace bcs::web {

void notify_frame_drawn(int frames) { bcs_js_frame_drawn(frames); }
void notify_error(const std::string& message) { bcs_js_app_error(message.c_str()); }
bool page_option(const char* name, bool fallback) { return bcs_js_option(name, fallback ? 1 : 0) != 0; }

}  // namespace bcs::web
