#pragma once
// A ValidationReport as text for people (multi-line, each problem with its fix) and as the
// JSON object of `bcs info --json` (schema 1: integer keys V E F chi components
// boundary_loops nonmanifold_edges nonmanifold_vertices, boolean orientable, genus integer or
// null, and the rest of the report).
#include <string>

#include <nlohmann/json.hpp>

#include "core/mesh/repair/validate.h"

namespace bcs {

std::string report_text(const ValidationReport& r);
nlohmann::json report_json(const ValidationReport& r);

}  // namespace bcs
