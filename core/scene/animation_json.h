#pragma once
// The animation's parameters (core/animate/inflation_params.h) in the scene JSON, under
// "realization": {"animation": {...}}. One flat object: "kind" and "t", then the keys of that
// kind only, each written only when it is set (an absent one is automatic):
//   ramification: vertex, size, transition, radius, centre, axis, spin_deg
//   handle:       loop, width, transition, outer_radius, inner_radius, centre, axis, spin_deg
// Reading throws Error (one line naming the key) for a wrong type, a key of the other kind or
// a t outside 0 .. 1.
#include <string>

#include <nlohmann/json.hpp>

#include "core/animate/inflation_params.h"

namespace bcs {

nlohmann::json animation_json(const InflationParams& a);
InflationParams animation_from_json(const nlohmann::json& j, const std::string& where);

}  // namespace bcs
