#pragma once
// Calls from the app into the page's JavaScript (public/js/bridge.js installs the handlers
// on the Emscripten module). Missing handlers are ignored.
#include <string>

namespace bcs::web {

// Module.onFrameDrawn(frames, surfaces): `surfaces` is how many surfaces the frame drew.
void notify_frame_drawn(int frames, int surfaces);
// Module.onAppError(message, repairLabel): shown on the page; a non-empty `repair_label`
// ("Fill 1 hole and open") is offered as a button that runs the bridge's applyRepair.
void notify_error(const std::string& message, const std::string& repair_label = "");
// Module.onAppNote(message): what an edit did unasked (shown as a note, not an error).
void notify_note(const std::string& message);
// Module.onAppEditDone(): an edit succeeded, so the page's message has had its time.
void notify_edit_done();
// performance.mark(name), for the benchmarks and tests that time the page.
void notify_mark(const char* name);
// Module.bcsOptions[name] when it is a boolean, else `fallback` (startApp's `options`).
bool page_option(const char* name, bool fallback);
// A number the page gives the app in bcsOptions (e.g. memoryMB), or `fallback`.
double page_number_option(const char* name, double fallback);

}  // namespace bcs::web
