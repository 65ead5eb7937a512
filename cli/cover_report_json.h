#pragma once
// The JSON form of a cover verification report, shared by `bcs cover` and `bcs verify`
// (keys as the cover issue lists them; null where a figure does not apply).
#include <nlohmann/json.hpp>

#include "core/cover/verify_cover.h"

namespace bcs::cli {

nlohmann::json cover_report_json(const CoverReport& r);

}  // namespace bcs::cli
