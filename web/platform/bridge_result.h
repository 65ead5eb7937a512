#pragma once
// The shape of every bridge answer, for `call` and the byte entry points alike:
// {"ok":true,"value":...}, or {"ok":false,"error":"one line"} when anything threw (the message
// is also shown on the page, once). A C++ exception never reaches the page as a crash.
#include <functional>
#include <string>

#include <nlohmann/json.hpp>

namespace bcs::web {

class App;

// Runs `fn` on the app (an error when it did not start) and answers as above.
std::string bridge_result(const std::function<nlohmann::json(App&)>& fn);

}  // namespace bcs::web
