#pragma once
// `bcs cover --realize MODE`: the verified cover realized as the app realizes it (the scene's
// realization stage, core/scene/realization_stage.h, at once and measured), and its report.
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "cli/args.h"
#include "cli/field_input.h"
#include "core/scene/realization_stage.h"

namespace bcs::cli {

// --realize MODE, or none; Error for an unknown mode or beside --realization / --layers.
std::optional<RealizationMode> realize_option(const Args& args);

// The realization of `cover` (built on in.mesh for in.field) with the default parameters of
// `mode`. Throws what the realization refuses (one line), and CoverError when the realized
// mesh fails its check.
std::shared_ptr<const RealizationStage> realize_cover(RealizationMode mode, const FieldInput& in,
                                                      std::shared_ptr<const VerifiedCover> cover);

// {mode, chi, components, genus (null unless connected), self_intersections}, measured on
// the realized mesh; and the same as one line for people.
nlohmann::json realization_report_json(const RealizationStage& s);
std::string realization_report_line(const RealizationStage& s);

}  // namespace bcs::cli
