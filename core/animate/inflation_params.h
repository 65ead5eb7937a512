#pragma once
// The inflation animations of the paper's section 7, as data: what a scene saves (JSON, URL,
// undo) and a bridge or lesson sets. An empty optional means "automatic": the animation
// classes fill it in (Inflation::resolved()), so a page can show the automatic value in its
// slider, and a user's edit sets it. Units:
//  - sizes, widths and radii are in bounding radii of the cover base (layer_placement.h's
//    Bounds), so one setting suits every mesh; distances on the cover are edge-path
//    distances with the base's edge lengths (edge_distances.h);
//  - centres are points in the space of the rest positions (mesh units), axes are directions
//    (any length but zero), angles are in degrees;
//  - t runs from 0 (the rest pose) to 1 (fully inflated).
#include <array>
#include <optional>

#include "core/common/enum_names.h"

namespace bcs {

enum class InflationKind { none, ramification, handle };
inline constexpr EnumName<InflationKind> kInflationKindNames[] = {
    {InflationKind::none, "none"},
    {InflationKind::ramification, "ramification"},
    {InflationKind::handle, "handle"},
};

// A neighbourhood R of a ramification point morphs into a hemisphere H; a ring H' around R
// keeps it attached to the rest, which stays fixed.
struct RamificationInflationParams {
  int vertex = -1;                                // the cover vertex: a ramification point (e > 1)
  std::optional<double> size;                     // radius of R, radii
  std::optional<double> transition;               // width of the ring H' around R, radii (0: no ring)
  std::optional<double> radius;                   // of the hemisphere, radii
  std::optional<std::array<double, 3>> centre;    // of the hemisphere's sphere
  std::optional<std::array<double, 3>> axis;      // from the centre towards the pole
  double spin_deg = 0;                            // turn of the disk about the axis
  bool operator==(const RamificationInflationParams&) const = default;
};

// A band (topological cylinder) around one of the cover's homology loops morphs into half a
// torus: the half above the plane through the torus's centre circle, so its two rims (the
// inner and outer equators) lie in that plane.
struct HandleInflationParams {
  int loop = 0;                                   // index into cover_handle_loops (handle_loops.h)
  std::optional<double> width;                    // of the band, across the loop, radii
  std::optional<double> transition;               // width of the ring around the band, radii (0: no ring)
  std::optional<double> outer_radius;             // of the half torus (its outer equator), radii
  std::optional<double> inner_radius;             // (its inner equator), radii
  std::optional<std::array<double, 3>> centre;    // of the torus
  std::optional<std::array<double, 3>> axis;      // the torus's axis, towards the top of the half
  double spin_deg = 0;                            // turn of the band about the axis
  bool operator==(const HandleInflationParams&) const = default;
};

struct InflationParams {
  InflationKind kind = InflationKind::none;
  RamificationInflationParams ramification;  // used when kind == ramification
  HandleInflationParams handle;              // used when kind == handle
  double t = 0;
  bool operator==(const InflationParams&) const = default;
};

}  // namespace bcs
