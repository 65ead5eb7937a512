#include "cli/realize_cover.h"

#include "core/common/error.h"
#include "core/common/plural.h"
#include "core/field/field_analysis.h"

namespace bcs::cli {

std::optional<RealizationMode> realize_option(const Args& args) {
  const auto mode = args.value("realize");
  if (!mode) return std::nullopt;
  if (args.has("realization") || args.has("layers"))
    throw Error("give --realize or --realization, not both (--realize colocated|stacked is the app's layout)");
  return parse_enum(kRealizationModeNames, *mode, "--realize");
}

std::shared_ptr<const RealizationStage> realize_cover(RealizationMode mode, const FieldInput& in,
                                                      std::shared_ptr<const VerifiedCover> cover) {
  auto field = std::make_shared<FieldStage>();
  field->mesh = in.mesh;
  field->generators = in.generators;
  field->field = in.field;
  field->analysis = analyze_field(field->mesh, field->field, field->generators);
  RealizationParams params;
  params.mode = mode;
  std::shared_ptr<const RealizationStage> stage = build_realization(params, std::move(field), std::move(cover));
  const RealizationCheck& check = *stage->check;
  if (!check.ok())
    throw CoverError("the " + std::string(enum_name(kRealizationModeNames, mode)) + " realization failed its check: " +
                     (check.report.failures.empty() ? std::to_string(check.wrong_lifted_indices) + " wrong lifted indices"
                                                    : check.report.failures.front()));
  return stage;
}

nlohmann::json realization_report_json(const RealizationStage& s) {
  const CoverReport& r = s.check->report;
  return {{"mode", enum_name(kRealizationModeNames, s.mode)},
          {"chi", r.chi_cover},
          {"components", r.components},
          {"genus", r.genus ? nlohmann::json(*r.genus) : nlohmann::json(nullptr)},
          {"self_intersections", *s.self_intersections}};
}

std::string realization_report_line(const RealizationStage& s) {
  const CoverReport& r = s.check->report;
  return "realization " + std::string(enum_name(kRealizationModeNames, s.mode)) + ": chi " + std::to_string(r.chi_cover) +
         ", " + count_noun(r.components, "component", "components") + ", genus " +
         (r.genus ? std::to_string(*r.genus) : "per component") + ", " + std::to_string(*s.self_intersections) +
         " self-intersecting triangle pairs (measured on the written mesh)";
}

}  // namespace bcs::cli
