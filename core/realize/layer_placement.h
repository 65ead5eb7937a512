#pragma once
// Where the layers of a cover go before any smoothing: layer l of a base point p is
//     apply_layer_transform(T_l, c, p) + (l - (N - 1) / 2) * spacing * z,
// c the centre of the base's bounding sphere (box centre, radius to the farthest vertex),
// T_l the user's layer transform (missing = identity). The spread along z is centred on the
// base, as in the web view's stacked layout (spacing 1.5 radii there), so the same numbers
// give the same picture. A cover vertex whose corners lie on several layers (over the
// essential cut graph, at ramification points) is placed at the mean over its corners of
// their layers' places, as stacked_positions does (cover_layout.h): the lifts of a base
// vertex on the cut then differ in height unless their fans split evenly.
#include <vector>

#include "core/cover/branched_cover.h"
#include "core/realize/layer_transform.h"

namespace bcs {

struct Bounds {
  Vec3 centre{0, 0, 0};  // of the axis-aligned box
  double radius = 1;     // to the farthest point (1 for an empty or one-point set)
};
Bounds bounds_of(const std::vector<Vec3>& points);

inline constexpr double kDefaultLayerSpacing = 1.5;  // in bounding radii of the base

struct LayerPlacement {
  int N = 1;
  Bounds base;
  double spacing = 0;                     // absolute, between consecutive layers along +z
  std::vector<LayerTransform> transforms;  // per layer; missing = identity
};

// `spacing_radii` in bounding radii of `base` (0 = colocated layers). Throws CoverError for
// more transforms than layers or a spacing that is negative or not finite.
LayerPlacement layer_placement(const SurfaceMesh& base, int N, std::vector<LayerTransform> transforms,
                               double spacing_radii = kDefaultLayerSpacing);
Vec3 place_on_layer(const LayerPlacement& placement, int layer, const Vec3& base_point);

// The distinct layers of each cover vertex's corners, in increasing order, with the number
// of its corners on each (CSR: vertex v has layers[first[v] .. first[v + 1]) and corners[...]).
struct VertexLayers {
  std::vector<int> first, layers, corners;
  int count(int v) const { return first[v + 1] - first[v]; }  // > 1: a stitched vertex
};
VertexLayers vertex_layers(const BranchedCover& cover);

// Per cover vertex: the mean of place_on_layer over its corners' layers, at its base vertex.
std::vector<Vec3> placed_positions(const VertexLayers& layers, const std::vector<int>& base_vertex,
                                   const std::vector<Vec3>& base_positions, const LayerPlacement& placement);
std::vector<Vec3> placed_positions(const BranchedCover& cover, const SurfaceMesh& base, const LayerPlacement& placement);

}  // namespace bcs
