#pragma once
// What a cover face is a part of (no GL): a layer, a tube or a docking station of the
// realization (core/realize/realization.h's RealizedPart), with its layer and, for tubes and
// stations, its cut-graph component. DrawnSurfaces::cover_face says which cover face of
// realization().cover a drawn face is. Every mode but tubes has only layers.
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
  int layer = -1;       // its layer (a station face: its sheet's)
  int component = -1;   // tube or station: its component; -1 on a layer
};

// The part of cover face `cover_face` of realization().cover, or nullopt when out of range.
std::optional<CoverPart> cover_face_part(const RealizationStage& r, int cover_face);
// The cover faces of one part: `layer` and `component` -1 match any.
std::vector<int> part_faces(const RealizationStage& r, RealizedPart part, int layer, int component);

}  // namespace bcs::web
