#pragma once
// Where the parts of a tube realization go, as plain data a scene can save and a user edits:
// a similarity per layer (a LayerTransform about the base's centre, as everywhere), one per
// docking station (a LayerTransform about the origin applied to its unit-sphere shape:
// translate = where it is, scale = its radius), and per tube its via points and how far its
// path runs straight out of the layer and into the station.
//
// The default layout (the paper's future work: automatic, and clear of collisions): the N
// layers on a ring around the z axis, layer l at angle 2 pi l / N, all turned alike so the
// mean direction of their openings faces the axis and their openings spread along z; each
// station on the axis at the height of its openings (pushed apart along z where stations
// would touch), its hole for layer l facing layer l; tubes as Bezier curves leaving each
// opening along its normal, through via points round the layer's bounding sphere where the
// opening faces away from the station. tube_realization.h then routes tubes around what
// they still hit.
#include <vector>

#include "core/realize/layer_transform.h"
#include "core/realize/tube_sweep.h"

namespace bcs {

struct TubePath {
  double leave = 0, arrive = 0;  // straight run out of the layer / into the station; 0 = a third of the span
  std::vector<Vec3> via;         // further control points between them (world coordinates)
  bool operator==(const TubePath&) const = default;
};

struct TubeLayout {
  std::vector<LayerTransform> layers;    // per layer, about the base's bounding-box centre
  std::vector<LayerTransform> stations;  // per component, about the origin (scale = radius)
  std::vector<TubePath> tubes;           // per component i and layer l at i * N + l
  bool operator==(const TubeLayout&) const = default;
};

// The path's Bezier control points: start, start + leave * start_direction, via...,
// end - arrive * end_direction, end.
std::vector<Vec3> tube_control_points(const TubeEnds& ends, const TubePath& path);

// What the default layout needs: the base's points (and their bounding-box centre), and per
// component its opening on the base (the tube ends of layer 0 with the cover colocated: start,
// start_direction and start_radius are the opening's).
struct LayoutInput {
  int N = 1;
  std::vector<Vec3> base_points;
  std::vector<TubeEnds> openings;
  double hole_half_angle = 0.5;  // of a station's holes on its unit sphere (radians)
};
TubeLayout default_tube_layout(const LayoutInput& input);

}  // namespace bcs
