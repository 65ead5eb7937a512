#pragma once
// What a drawn cover face is a part of (no GL): a layer, a tube or a docking station of the
// realization (core/realize/realization.h's RealizedPart), with the layer it is drawn with and,
// for tubes and stations, its cut-graph component. Drawn surface 1 + l shows faces
// l * F .. (l + 1) * F - 1 of realization().cover (F its base's faces), so (surface, face) is
// one cover face. Every mode but tubes has only layers.
#include <optional>
#include <vector>

#include "core/common/enum_names.h"
#include "core/realize/realization.h"
#include "core/scene/realization_stage.h"

namespace bcs::web {

// The part's name in state() and the bridge (core/realize/realization.h's RealizedPart).
inline constexpr EnumName<RealizedPart> kRealizedPartNames[] = {
    {RealizedPart::layer, "layer"}, {RealizedPart::tube, "tube"}, {RealizedPart::station, "station"}};

struct CoverPart {
  RealizedPart part = RealizedPart::layer;
  int cover_face = -1;  // of realization().cover
  int layer = -1;       // the layer it is drawn with (a station face: its sheet's)
  int component = -1;   // tube or station: its component; -1 on a layer
};

// The part drawn surface `surface` (>= 1) face `face` shows, or nullopt when there is no such face.
std::optional<CoverPart> cover_part(const RealizationStage& r, int surface, int face);
// The part of cover face `cover_face` of realization().cover, or nullopt when out of range.
std::optional<CoverPart> cover_face_part(const RealizationStage& r, int cover_face);
// The cover faces of one part: `layer` and `component` -1 match any.
std::vector<int> part_faces(const RealizationStage& r, RealizedPart part, int layer, int component);

}  // namespace bcs::web
