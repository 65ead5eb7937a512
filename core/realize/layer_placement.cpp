#include "core/realize/layer_placement.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/common/error.h"

namespace bcs {

Bounds bounds_of(const std::vector<Vec3>& points) {
  Bounds b;
  if (points.empty()) return b;
  Vec3 lo = points[0], hi = lo;
  for (const Vec3& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  b.centre = 0.5 * (lo + hi);
  double r = 0;
  for (const Vec3& p : points) r = std::max(r, (p - b.centre).norm());
  b.radius = r > 0 ? r : 1;
  return b;
}

LayerPlacement layer_placement(const SurfaceMesh& base, int N, std::vector<LayerTransform> transforms,
                               double spacing_radii) {
  if (static_cast<int>(transforms.size()) > N)
    throw CoverError(std::to_string(transforms.size()) + " layer transforms given for " + std::to_string(N) +
                     " layers: give at most one per layer");
  if (!(spacing_radii >= 0) || !std::isfinite(spacing_radii))
    throw CoverError("layer spacing " + std::to_string(spacing_radii) + " is not a finite number >= 0 (in bounding radii)");
  LayerPlacement p;
  p.N = N;
  p.base = bounds_of(base.positions());
  p.spacing = spacing_radii * p.base.radius;
  p.transforms = std::move(transforms);
  return p;
}

Vec3 place_on_layer(const LayerPlacement& placement, int layer, const Vec3& base_point) {
  const Vec3 spread(0, 0, (layer - 0.5 * (placement.N - 1)) * placement.spacing);
  if (layer >= static_cast<int>(placement.transforms.size())) return base_point + spread;
  return apply_layer_transform(placement.transforms[layer], placement.base.centre, base_point) + spread;
}

VertexLayers vertex_layers(const BranchedCover& cover) {
  const SurfaceMesh& m = cover.mesh;
  // Each corner's (vertex, layer), sorted and made unique: the distinct layers per vertex.
  std::vector<long long> keys(m.num_halfedges());
  for (int h = 0; h < m.num_halfedges(); ++h)
    keys[h] = static_cast<long long>(m.tail(h)) * cover.N + cover.layer(SurfaceMesh::face_of(h));
  std::sort(keys.begin(), keys.end());
  VertexLayers out;
  out.first.assign(m.num_vertices() + 1, 0);
  for (size_t i = 0; i < keys.size(); ++i) {
    if (i > 0 && keys[i] == keys[i - 1]) {
      ++out.corners.back();
      continue;
    }
    ++out.first[keys[i] / cover.N + 1];
    out.layers.push_back(static_cast<int>(keys[i] % cover.N));
    out.corners.push_back(1);
  }
  for (int v = 0; v < m.num_vertices(); ++v) out.first[v + 1] += out.first[v];
  return out;
}

std::vector<Vec3> placed_positions(const VertexLayers& layers, const std::vector<int>& base_vertex,
                                   const std::vector<Vec3>& base_positions, const LayerPlacement& placement) {
  std::vector<Vec3> out(base_vertex.size(), Vec3::Zero());
  for (size_t v = 0; v < base_vertex.size(); ++v) {
    int corners = 0;
    for (int i = layers.first[v]; i < layers.first[v + 1]; ++i) {
      out[v] += layers.corners[i] * place_on_layer(placement, layers.layers[i], base_positions[base_vertex[v]]);
      corners += layers.corners[i];
    }
    if (corners > 0) out[v] /= corners;  // else an unused vertex
  }
  return out;
}

std::vector<Vec3> placed_positions(const BranchedCover& cover, const SurfaceMesh& base, const LayerPlacement& placement) {
  return placed_positions(vertex_layers(cover), cover.base_vertex, base.positions(), placement);
}

}  // namespace bcs
