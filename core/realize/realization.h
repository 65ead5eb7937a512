#pragma once
// A realization is a choice of 3D positions for the vertices of a verified cover; it never
// invents topology (docs/realization.md). The cover it places is the scene's cover, or, for
// modes that need more rings around the singularities (tubes), the cover rebuilt on a refined
// base; either way every cover vertex keeps its base vertex, so fibers, layer colours, glyphs
// and the LIC of the lifted field work on every realization unchanged.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/enum_names.h"
#include "core/mesh/vec3.h"

namespace bcs {

enum class RealizationMode {
  colocated,  // every cover vertex at its base vertex (the exact picture files carry)
  stacked,    // layer l lifted by l x spacing; shared vertices at the mean of their layers
  laplacian,  // layers placed by their transforms, the rest by cotangent Laplacian smoothing (4.2.1)
  tubes,      // layers apart, joined by tubes to one docking station per cut-graph component (4.2.2)
};
inline constexpr EnumName<RealizationMode> kRealizationModeNames[] = {
    {RealizationMode::colocated, "colocated"},
    {RealizationMode::stacked, "stacked"},
    {RealizationMode::laplacian, "laplacian"},
    {RealizationMode::tubes, "tubes"},
};

// The modes a scene, the CLI and the bridge accept until the realization stage computes the
// other two: laplacian and tubes are refused like a typo, with the accepted names
// (Error "WHAT must be colocated or stacked, got 'X'").
inline RealizationMode parse_scene_realization_mode(std::string_view text, std::string_view what) {
  for (RealizationMode m : {RealizationMode::colocated, RealizationMode::stacked})
    if (text == enum_name(kRealizationModeNames, m)) return m;
  throw Error(std::string(what) + " must be colocated or stacked, got " + quoted(text));
}

// What part of a realization a cover face belongs to (for colouring and hit tests).
enum class RealizedPart : std::uint8_t { layer, tube, station };

struct Realization {
  RealizationMode mode = RealizationMode::colocated;
  std::vector<Vec3> positions;  // per vertex of the cover it realizes
};

}  // namespace bcs
