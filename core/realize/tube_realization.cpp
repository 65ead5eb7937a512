#include "core/realize/tube_realization.h"

#include <cmath>
#include <string>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include "core/common/stopwatch.h"

#include "core/common/error.h"
#include "core/realize/layer_placement.h"
#include "core/realize/tube_path.h"

namespace bcs {

namespace {

const std::vector<Vec3>& base_positions(const TubeRealization& r) { return r.base.stage.safe.mesh.positions(); }

void place_layer(TubeRealization& r, int l) {
  const std::vector<int>& base_vertex = r.base.stage.cover.base_vertex;
  for (int v : r.layer_vertices[l])
    r.realization.positions[v] = apply_layer_transform(r.layout.layers[l], r.centre, base_positions(r)[base_vertex[v]]);
}

void place_station(TubeRealization& r, int i) {
  const StationShape& s = r.stations[i];
  for (size_t j = 0; j < s.vertices.size(); ++j)
    r.realization.positions[s.vertices[j]] = apply_layer_transform(r.layout.stations[i], Vec3::Zero(), s.local[j]);
}

void place_tube(TubeRealization& r, int i, int l) {
  const TubeEnds ends = tube_ends(r.tubes[i], l, r.realization.positions);
  sweep_tube(r.tubes[i], l, tube_control_points(ends, r.layout.tubes[i * r.N() + l]), r.realization.positions);
}

void place_all(TubeRealization& r) {
  for (int l = 0; l < r.N(); ++l) place_layer(r, l);
  for (int i = 0; i < r.components(); ++i) place_station(r, i);
  for (int i = 0; i < r.components(); ++i)
    for (int l = 0; l < r.N(); ++l) place_tube(r, i, l);
}

// Per cover face its part, component and layer; per layer the vertices its transform places
// (those of its faces that no station or tube interior holds).
void classify(TubeRealization& r) {
  const BranchedCover& cover = r.base.stage.cover;
  const TubeRegions& regions = r.base.regions;
  const int nf = cover.mesh.num_faces();
  r.face_part.resize(nf);
  r.face_component.resize(nf);
  r.face_layer.resize(nf);
  for (int cf = 0; cf < nf; ++cf) {
    r.face_part[cf] = regions.face_part[cover.base_face(cf)];
    r.face_component[cf] = regions.face_component[cover.base_face(cf)];
    r.face_layer[cf] = cover.layer(cf);
  }
  std::vector<char> held(cover.mesh.num_vertices(), 0);
  for (const StationShape& s : r.stations)
    for (int v : s.vertices) held[v] = 1;
  for (const TubeGeometry& g : r.tubes)
    for (const std::vector<int>& inner : g.interior)
      for (int v : inner) held[v] = 1;
  r.layer_vertices.assign(r.N(), {});
  for (int cf = 0; cf < nf; ++cf)
    for (int v : cover.mesh.triangle(cf))
      if (!held[v]) {
        held[v] = 1;
        r.layer_vertices[r.face_layer[cf]].push_back(v);
      }
}

void check_component(const TubeRealization& r, int i) {
  if (i < 0 || i >= r.components())
    throw CoverError("docking station " + std::to_string(i) + " does not exist: this realization has " +
                     std::to_string(r.components()) + " (0 to " + std::to_string(r.components() - 1) + ")");
}

void check_layer(const TubeRealization& r, int l) {
  if (l < 0 || l >= r.N())
    throw CoverError("layer " + std::to_string(l) + " does not exist: this cover has " + std::to_string(r.N()) + " layers");
}

void check_finite(const LayerTransform& t, const char* what) {
  bool ok = std::isfinite(t.scale) && t.scale > 0;
  for (int a = 0; a < 3; ++a) ok = ok && std::isfinite(t.translate[a]) && std::isfinite(t.rotate_deg[a]);
  if (!ok) throw CoverError(std::string(what) + " placement is not finite numbers with a positive scale");
}

void check_path(const TubePath& p) {
  bool ok = std::isfinite(p.leave) && std::isfinite(p.arrive) && p.leave >= 0 && p.arrive >= 0;
  for (const Vec3& v : p.via) ok = ok && v.allFinite();
  if (!ok) throw CoverError("a tube path needs finite via points and straight runs >= 0");
}

}  // namespace

TubeRealization realize_tubes(const SurfaceMesh& field_mesh, const RosyField& field, const std::vector<int>& k,
                              const TubeOptions& options) {
  TubeRealization r;
  auto tt = std::chrono::steady_clock::now();
  r.base = build_tube_base(field_mesh, field, k, options);
  if (getenv("TUBE_DEBUG")) fprintf(stderr, "base %.1f ms\n", ms_since(tt));
  tt = std::chrono::steady_clock::now();
  const BranchedCover& cover = r.base.stage.cover;
  const SurfaceMesh& base = r.base.stage.safe.mesh;
  for (const TubeComponent& c : r.base.regions.components) {
    r.stations.push_back(docking_station(cover, base, c));
    r.tubes.push_back(tube_geometry(cover, base, c, r.base.tube_s, r.base.tube_theta));
  }
  if (getenv("TUBE_DEBUG")) fprintf(stderr, "stations+tubes %.1f ms\n", ms_since(tt));
  tt = std::chrono::steady_clock::now();
  classify(r);
  r.centre = bounds_of(base.positions()).centre;
  r.realization.mode = RealizationMode::tubes;
  r.realization.positions = cover.mesh.positions();
  LayoutInput in;
  in.N = cover.N;
  in.base_points = base.positions();
  in.hole_half_angle = station_hole_half_angle(cover.N);
  for (const TubeGeometry& g : r.tubes) in.openings.push_back(tube_ends(g, 0, r.realization.positions));
  r.layout = default_tube_layout(in);
  place_all(r);
  if (getenv("TUBE_DEBUG")) fprintf(stderr, "layout+place %.1f ms\n", ms_since(tt));
  return r;
}

void set_station_placement(TubeRealization& r, int component, const LayerTransform& placement) {
  check_component(r, component);
  check_finite(placement, "a docking station's");
  r.layout.stations[component] = placement;
  place_station(r, component);
  for (int l = 0; l < r.N(); ++l) place_tube(r, component, l);
}

void move_station(TubeRealization& r, int component, const Vec3& position) {
  check_component(r, component);
  LayerTransform t = r.layout.stations[component];
  t.translate = {position.x(), position.y(), position.z()};
  set_station_placement(r, component, t);
}

void set_layer_placement(TubeRealization& r, int layer, const LayerTransform& placement) {
  check_layer(r, layer);
  check_finite(placement, "a layer's");
  r.layout.layers[layer] = placement;
  place_layer(r, layer);
  for (int i = 0; i < r.components(); ++i) place_tube(r, i, layer);
}

void set_tube_path(TubeRealization& r, int component, int layer, const TubePath& path) {
  check_component(r, component);
  check_layer(r, layer);
  check_path(path);
  r.layout.tubes[component * r.N() + layer] = path;
  place_tube(r, component, layer);
}

void reroute_tube(TubeRealization& r, int component, int layer, const std::vector<Vec3>& stroke) {
  check_component(r, component);
  check_layer(r, layer);
  TubePath p = r.layout.tubes[component * r.N() + layer];
  p.via = filter_stroke(stroke);
  set_tube_path(r, component, layer, p);
}

void set_tube_layout(TubeRealization& r, const TubeLayout& layout) {
  if (layout.layers.size() != static_cast<size_t>(r.N()) || layout.stations.size() != static_cast<size_t>(r.components()) ||
      layout.tubes.size() != static_cast<size_t>(r.N() * r.components()))
    throw CoverError("a tube layout for " + std::to_string(layout.layers.size()) + " layers and " +
                     std::to_string(layout.stations.size()) + " stations does not fit this realization (" +
                     std::to_string(r.N()) + " and " + std::to_string(r.components()) + ")");
  for (const LayerTransform& t : layout.layers) check_finite(t, "a layer's");
  for (const LayerTransform& t : layout.stations) check_finite(t, "a docking station's");
  for (const TubePath& p : layout.tubes) check_path(p);
  r.layout = layout;
  place_all(r);
}

SurfaceMesh realized_mesh(const TubeRealization& r) {
  SurfaceMesh m = r.cover_mesh();
  m.positions() = r.realization.positions;
  return m;
}

}  // namespace bcs
