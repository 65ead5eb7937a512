#pragma once
// How clear a tube's path is of what it could hit, measured on simple shapes so a router can
// afford it on every frame of a drag (issue 10: re-routing after a station move). A tube is
// its centre line (the path's Bezier curve, tube_layout.h, sampled evenly in the curve's
// parameter) with a radius per sample (its two ends' radii blended by a smoothstep, as the
// sweep blends them). It must keep `margin` (a share of its radius) between its surface and:
//   - every docking station's ball (the station's shape lies in the ball about its frame's
//     origin that holds its unit-frame vertices, scaled), its own station's ball away from
//     the hole it docks at;
//   - every layer: the vertices of the base's layer faces, placed by the layer's transform,
//     each taken as a ball of `spacing` (the half-diagonal of the layer's longest edge, so
//     that the surface between vertices is covered); near its opening, its own layer at half
//     the height above the opening's plane (a straight tube is farther), and never behind it;
//   - every other tube (the two tubes of one station near that station, and the two tubes of
//     one layer near that layer, may meet where their holes and openings lie side by side);
//   - itself, between samples farther apart along it than half a turn round its radius;
// and it must not bend tighter than `kBendRadii` times its radius (a tighter bend folds the
// swept circles onto each other; the sweep thins the tube there rather than fold it).
//
// The shortfalls are squared hinges: zero when the tube is clear, with a gradient per
// sample; `violation` is in units of the tube's radius squared.
#include <array>
#include <utility>
#include <vector>

#include "core/realize/tube_layout.h"
#include "core/realize/tube_sweep.h"

namespace bcs {

inline constexpr double kBendRadii = 1.6;       // least radius of curvature when routing, in tube radii
inline constexpr double kTouchBendRadii = 1.2;  // ... at the least (1 / 0.85: the sweep thins a tube beyond)
inline constexpr double kClearMargin = 0.25;    // wanted gap between surfaces, in tube radii

// A tube's ends in the frames they never leave: the opening in the base's frame (its layer's
// transform identity), the hole in its station's frame (station transform identity).
struct RestEnds {
  Vec3 start{0, 0, 0}, start_direction{0, 0, 1};
  double start_radius = 0;
  Vec3 end{0, 0, 0}, end_direction{0, 0, 1};
  double end_radius = 0;
};

struct SampledTube {
  int component = -1, layer = -1;
  std::vector<Vec3> point;
  std::vector<double> radius;
  Vec3 start{0, 0, 0}, end{0, 0, 0};
  Vec3 start_direction{0, 0, 1};
  double start_radius = 0, spacing = 0;  // the opening's radius, the layer's vertex balls (world)
  double start_zone = 0, end_zone = 0;   // near its ends it may meet the tubes of its layer / station
  Vec3 lo{0, 0, 0}, hi{0, 0, 0};        // box of the samples grown by their radii
};

// The shapes of one realization, set up once (what the layout does not change).
class TubeClearance {
 public:
  TubeClearance() = default;
  // `layer_points`: base positions of the vertices of layer faces; `spacing`: see above;
  // `centre`: what layer transforms turn about; `station_radius`: per component, in its
  // frame; `rest`: per tube (component i, layer l at i * N + l).
  TubeClearance(int N, const Vec3& centre, const std::vector<Vec3>& layer_points, double spacing,
                std::vector<double> station_radius, std::vector<RestEnds> rest);

  int N() const { return N_; }
  int tubes() const { return static_cast<int>(rest_.size()); }
  bool empty() const { return rest_.empty(); }
  double station_radius(const TubeLayout& layout, int component) const;
  Vec3 station_centre(const TubeLayout& layout, int component) const;
  // The tube's ends where `layout` puts its layer and station (tube_ends of the placed rims).
  TubeEnds ends(const TubeLayout& layout, int tube) const;
  SampledTube sample(const TubeLayout& layout, int tube, const std::vector<Vec3>& control) const;

  // The squared shortfalls of `t` against the stations, layers, `others` (tubes other than
  // itself) and itself, plus its bends; `gradient` (per sample, if not null) gets their
  // gradient. `margin` in tube radii (kClearMargin to route, 0 to say whether it touches).
  double violation(const TubeLayout& layout, const SampledTube& t, const std::vector<SampledTube>& others,
                   double margin, std::vector<Vec3>* gradient) const;
  // The distance from `p` to the nearest layer surface point, as modelled (infinity beyond `reach`).
  double layer_distance(const TubeLayout& layout, int layer, const Vec3& p, double reach, Vec3* away) const;

 private:
  // layer_distance with the layer's rotation given (the router asks per sample and layer).
  double layer_distance(const LayerTransform& T, const Eigen::Matrix3d& R, const Vec3& p, double reach, Vec3* away) const;

  int N_ = 1;
  Vec3 centre_{0, 0, 0};
  double spacing_ = 0, cell_ = 1;
  std::vector<Vec3> points_;                              // sorted by cell
  std::vector<long long> cell_key_;                       // per point, its cell's key (sorted)
  // The cells of the points' bounding box, densely (x, then y, then z, as the keys sort):
  // per cell the first of its points, so a column of cells is one range of points_ (empty
  // when the box has too many cells; the keys are then searched).
  std::array<long long, 3> grid_lo_{0, 0, 0}, grid_n_{0, 0, 0};
  std::vector<int> cell_start_;
  // The points in cells (x, y, z_lo .. z_hi), as a range of points_.
  std::pair<int, int> column(long long x, long long y, long long z_lo, long long z_hi) const;
  std::vector<double> station_radius_;
  std::vector<RestEnds> rest_;
};

}  // namespace bcs
