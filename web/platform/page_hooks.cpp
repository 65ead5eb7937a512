#include "web/platform/page_hooks.h"

#include <emscripten/emscripten.h>

EM_JS(void, bcs_js_frame_drawn, (int frames, int surfaces), {
  if (Module['onFrameDrawn']) Module['onFrameDrawn'](frames, surfaces);
});

EM_JS(void, bcs_js_app_error, (const char* message, const char* repair), {
  const text = UTF8ToString(message);
  const label = UTF8ToString(repair);
  if (Module['onAppError']) Module['onAppError'](text, label || undefined);
  else console.error(text);
});

EM_JS(void, bcs_js_app_note, (const char* message), {
  if (Module['onAppNote']) Module['onAppNote'](UTF8ToString(message));
});

EM_JS(void, bcs_js_edit_done, (), {
  if (Module['onAppEditDone']) Module['onAppEditDone']();
});

EM_JS(void, bcs_js_mark, (const char* name), {
  if (typeof performance !== 'undefined' && performance.mark) performance.mark(UTF8ToString(name));
});

EM_JS(int, bcs_js_option, (const char* name, int fallback), {
  const options = Module['bcsOptions'] || {};
  const value = options[UTF8ToString(name)];
  return typeof value === 'boolean' ? (value ? 1 : 0) : fallback;
});

EM_JS(double, bcs_js_number_option, (const char* name, double fallback), {
  const value = (Module['bcsOptions'] || {})[UTF8ToString(name)];
  return typeof value === 'number' && isFinite(value) ? value : fallback;
});

namespace bcs::web {

void notify_frame_drawn(int frames, int surfaces) { bcs_js_frame_drawn(frames, surfaces); }
void notify_error(const std::string& message, const std::string& repair_label) {
  bcs_js_app_error(message.c_str(), repair_label.c_str());
}
void notify_note(const std::string& message) { bcs_js_app_note(message.c_str()); }
void notify_edit_done() { bcs_js_edit_done(); }
void notify_mark(const char* name) { bcs_js_mark(name); }
bool page_option(const char* name, bool fallback) { return bcs_js_option(name, fallback ? 1 : 0) != 0; }
double page_number_option(const char* name, double fallback) { return bcs_js_number_option(name, fallback); }

}  // namespace bcs::web
