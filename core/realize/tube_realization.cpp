#include "core/realize/tube_realization.h"

#include <array>
#include <cmath>
#include <string>

#include "core/common/error.h"
#include "core/realize/layer_placement.h"
#include "core/realize/self_intersections.h"
#include "core/realize/tube_path.h"

namespace bcs {

namespace {

const std::vector<Vec3>& base_positions(const TubeRealization& r) { return r.base.verified.safe.mesh.positions(); }

void place_layer(TubeRealization& r, int l) {
  const std::vector<int>& base_vertex = r.base.verified.cover.base_vertex;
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
  const BranchedCover& cover = r.base.verified.cover;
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

Vec3 centroid(const std::vector<Vec3>& p, const std::array<int, 3>& t) { return (p[t[0]] + p[t[1]] + p[t[2]]) / 3; }

// Tubes that cross something get a via point at the middle of their path (if they have
// none) and their via points pushed away from what they cross, across the path; then the
// count again, at most `rounds` times. A station's own self-intersections (larger groups)
// are nothing a tube can route around and are left alone.
void route_tubes(TubeRealization& r, int rounds) {
  const auto& tri = r.cover_mesh().triangles();
  for (r.routing_rounds = 0;; ++r.routing_rounds) {
    const auto pairs = self_intersecting_pairs(r.realization.positions, tri);
    r.self_intersections = static_cast<long long>(pairs.size());
    if (pairs.empty() || r.routing_rounds == rounds) return;
    std::vector<Vec3> away(r.tubes.size() * r.N(), Vec3::Zero());
    bool any = false;
    for (const auto& [a, b] : pairs)
      for (const auto& [x, y] : {std::pair(a, b), std::pair(b, a)}) {
        if (r.face_part[x] != RealizedPart::tube) continue;
        const Vec3 d = centroid(r.realization.positions, tri[x]) - centroid(r.realization.positions, tri[y]);
        away[r.face_component[x] * r.N() + r.face_layer[x]] += d.norm() > 0 ? d.normalized() : Vec3::UnitZ();
        any = true;
      }
    if (!any) return;
    for (size_t t = 0; t < away.size(); ++t) {
      if (away[t].norm() == 0) continue;
      const int i = static_cast<int>(t) / r.N(), l = static_cast<int>(t) % r.N();
      const TubeEnds ends = tube_ends(r.tubes[i], l, r.realization.positions);
      TubePath& path = r.layout.tubes[t];
      const std::vector<Vec3> control = tube_control_points(ends, path);
      if (path.via.empty()) path.via.push_back(bezier_point(control, 0.5));
      const Vec3 along = (ends.end - ends.start).normalized();
      Vec3 push = away[t] - away[t].dot(along) * along;
      if (push.norm() < 1e-9) push = away[t];
      for (Vec3& v : path.via) v += 0.6 * std::max(ends.start_radius, ends.end_radius) * push.normalized();
      place_tube(r, i, l);
    }
  }
}

}  // namespace

TubeRealization realize_tubes(const SurfaceMesh& field_mesh, const RosyField& field, const std::vector<int>& k,
                              const TubeOptions& options) {
  TubeRealization r;
  r.base = build_tube_base(field_mesh, field, k, options);
  const BranchedCover& cover = r.base.verified.cover;
  const SurfaceMesh& base = r.base.verified.safe.mesh;
  for (const TubeComponent& c : r.base.regions.components) {
    r.stations.push_back(docking_station(cover, base, c));
    r.tubes.push_back(tube_geometry(cover, base, c, r.base.tube_s, r.base.tube_theta));
  }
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
  route_tubes(r, options.routing_rounds);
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
  // The via points of the layer's tubes move with it, so a route round the layer stays round it.
  const LayerTransform& old = r.layout.layers[layer];
  const Eigen::Matrix3d back = layer_rotation(old).transpose();
  const Vec3 old_t(old.translate[0], old.translate[1], old.translate[2]);
  for (int i = 0; i < r.components(); ++i)
    for (Vec3& v : r.layout.tubes[i * r.N() + layer].via)
      v = apply_layer_transform(placement, r.centre, r.centre + back * (v - r.centre - old_t) / old.scale);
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
