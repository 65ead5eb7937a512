#pragma once
// --json and --report FILE, as `info`, `field` and `cover` take them: one JSON object, on
// stdout and/or in a file, so every command's machine output is written the same way.
#include <nlohmann/json.hpp>

#include "cli/args.h"

namespace bcs::cli {

// Writes `report` (indented, one trailing newline) to the --report FILE if given (Error when
// it cannot be written), and on stdout for --json. True when it was printed: the command
// then prints nothing else on stdout.
bool write_json_report(const Args& args, const nlohmann::json& report);

}  // namespace bcs::cli
