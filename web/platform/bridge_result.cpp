#include "web/platform/bridge_result.h"

#include <exception>

#include "core/common/error.h"
#include "web/platform/app.h"
#include "web/platform/error_text.h"

namespace bcs::web {

std::string bridge_result(const std::function<nlohmann::json(App&)>& fn) {
  App* a = app();
  try {
    if (!a) throw Error("the 3D view did not start (see the message above the canvas)");
    return nlohmann::json{{"ok", true}, {"value", fn(*a)}}.dump();
  } catch (const std::exception& e) {
    const std::string text = error_text(e);
    if (a) a->report_error(text);
    return nlohmann::json{{"ok", false}, {"error", text}}.dump();
  }
}

}  // namespace bcs::web
