#pragma once
// The cover tools' bridge commands (web/README.md, "Cover tools"): where parts are on screen
// (for tests and lessons that press on them), the part under a pixel, the handle selection
// and making it a deformation handle. scene_command() forwards names it does not know here.
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "web/platform/app.h"

namespace bcs::web {

// nullopt when `name` is not a cover-tool command; throws bcs::Error (one line) when refused.
std::optional<nlohmann::json> cover_tool_command(App& app, const std::string& name, const nlohmann::json& args);

}  // namespace bcs::web
