#pragma once
// Diagnostics for the page's recovery (tests/browser/recovery.test.mjs; web/README.md,
// "Robustness"): a real abort (std::abort: what a failed assertion or std::terminate does) or
// trap (`unreachable`: what a wasm fault does) inside the module, now (inside a bridge call)
// or at the start of the next frame (inside the browser's animation callback). The page must
// then restart the module from its autosaved scene. Only the bridge's `injectFault` calls it.
#include <string>

namespace bcs::web {

// kind "abort" or "trap", when "now" or "frame"; throws bcs::Error for anything else.
void inject_fault(const std::string& kind, const std::string& when);
// Called first in every frame: runs a fault asked for "frame".
void run_pending_fault();

}  // namespace bcs::web
