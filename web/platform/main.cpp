// Entry point of the web app: create the App on the page's canvas and hand the browser's
// animation loop to it. A failure to start (no WebGL2) becomes a message on the page.
#include <emscripten/emscripten.h>

#include <exception>
#include <memory>

#include "web/platform/app.h"
#include "web/platform/error_text.h"
#include "web/platform/fault_injection.h"
#include "web/platform/page_hooks.h"

namespace {
void tick() {
  bcs::web::App* a = bcs::web::app();
  if (!a) return;
  bcs::web::run_pending_fault();  // a test's injected fault, inside the animation callback
  try {
    a->tick(emscripten_get_now());
  } catch (const std::exception& e) {
    a->report_error(bcs::web::error_text(e));
  }
}
}  // namespace

int main() {
  try {
    bcs::web::set_app(std::make_unique<bcs::web::App>("#canvas"));
  } catch (const std::exception& e) {
    bcs::web::notify_error(e.what());
    return 0;
  }
  emscripten_set_main_loop(tick, 0, false);
  return 0;
}
