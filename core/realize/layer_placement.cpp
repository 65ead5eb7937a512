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
  const int nv = m.num_vertices();
  // Each vertex's corners' layers, bucketed by vertex, then sorted and counted per vertex (a
  // vertex has few corners: linear, where one sort of all corners was not).
  std::vector<int> start(nv + 1, 0);
  for (int h = 0; h < m.num_halfedges(); ++h) ++start[m.tail(h) + 1];
  for (int v = 0; v < nv; ++v) start[v + 1] += start[v];
  std::vector<int> fill(start.begin(), start.end() - 1), layer(m.num_halfedges());
  for (int h = 0; h < m.num_halfedges(); ++h) layer[fill[m.tail(h)]++] = cover.layer(SurfaceMesh::face_of(h));
  VertexLayers out;
  out.first.assign(nv + 1, 0);
  for (int v = 0; v < nv; ++v) {
    const auto begin = layer.begin() + start[v], end = layer.begin() + start[v + 1];
    std::sort(begin, end);
    for (auto it = begin; it != end; ++it) {
      if (it != begin && *it == *(it - 1)) {
        ++out.corners.back();
        continue;
      }
      out.layers.push_back(*it);
      out.corners.push_back(1);
    }
    out.first[v + 1] = static_cast<int>(out.layers.size());
  }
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
