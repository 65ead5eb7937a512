#include "web/platform/fault_injection.h"

#include <cstdlib>

#include "core/common/error.h"
#include "core/common/quoted.h"

namespace bcs::web {

namespace {
std::string g_pending;  // the kind asked for the next frame, or empty

[[noreturn]] void fault(const std::string& kind) {
  if (kind == "abort") std::abort();
  __builtin_trap();
}
}  // namespace

void inject_fault(const std::string& kind, const std::string& when) {
  if (kind != "abort" && kind != "trap") throw Error("fault kind " + quoted(kind) + " is unknown: use abort or trap");
  if (when == "now") fault(kind);
  if (when != "frame") throw Error("fault time " + quoted(when) + " is unknown: use now or frame");
  g_pending = kind;
}

void run_pending_fault() {
  if (!g_pending.empty()) fault(g_pending);
}

}  // namespace bcs::web
