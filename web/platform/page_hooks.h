#pragma once
// Calls from the app into the page's JavaScript (public/js/bridge.js installs the handlers
// on the Emscripten module). Missing handlers are ignored.
#include <string>

namespace bcs::web {

void notify_frame_drawn(int frames);           // Module.onFrameDrawn(frames)
void notify_error(const std::string& message); // Module.onAppError(message): shown on the page
// Module.bcsOptions[name] when it is a boolean, else `fallback` (startApp's `options`).
bool page_option(const char* name, bool fallback);

}  // namespace bcs::web
