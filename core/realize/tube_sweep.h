#pragma once
// A tube: the lift to one layer of a component's annulus, placed as a surface swept along
// its path. The annulus is charted once onto the flat cylinder (s from the layer's rim to
// the station's, theta around); a vertex at (s, theta) goes to the circle of radius r(s) at
// arc length s along the path, at angle theta + phi(s) in the rotation-minimising frame,
// plus the rims' own offsets from their best-fitting circles (as Fourier series of 8
// harmonics, without the zigzag of the rim's edges), faded out along the first and last 30%.
// Radii and phases at the two ends are fitted to the rims; phi turns linearly between them.
//
// Only the tube's interior vertices are written: its rims belong to the layer and the
// station, which are placed first.
#include <vector>

#include "core/cover/branched_cover.h"
#include "core/realize/tube_chart.h"
#include "core/realize/tube_regions.h"

namespace bcs {

// What the tubes of one component share: the annulus, its chart, and its lift per layer.
struct TubeGeometry {
  FacePatch annulus;                          // base faces D'_i minus D_i
  AnnulusChart chart;
  std::vector<std::vector<int>> lift;         // per layer: per annulus vertex its cover vertex
  std::vector<std::vector<int>> interior;     // per layer: cover vertices the tube places
};
// `s`, `theta`: the annulus chart per base vertex (TubeBase::tube_s, tube_theta). Throws
// CoverError when the region is not an annulus with one rim at s = 0 and one at s = 1.
TubeGeometry tube_geometry(const BranchedCover& cover, const SurfaceMesh& base, const TubeComponent& c,
                           const std::vector<double>& s, const std::vector<double>& theta);

// Where a tube starts and ends, read from its rims' current positions: rim centres, the
// directions the tube leaves the layer and enters the station (unit), mean radii.
struct TubeEnds {
  Vec3 start{0, 0, 0}, start_direction{0, 0, 1}, end{0, 0, 0}, end_direction{0, 0, 1};
  double start_radius = 0, end_radius = 0;
};
TubeEnds tube_ends(const TubeGeometry& g, int layer, const std::vector<Vec3>& positions);

// Writes the tube's interior vertices (cover ids) in `positions` for the path's control
// points (first = ends.start, last = ends.end).
void sweep_tube(const TubeGeometry& g, int layer, const std::vector<Vec3>& control, std::vector<Vec3>& positions);

}  // namespace bcs
