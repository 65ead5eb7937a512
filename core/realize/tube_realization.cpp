#include "core/realize/tube_realization.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <string>

#include "core/common/error.h"
#include "core/realize/layer_placement.h"
#include "core/realize/self_intersections.h"
#include "core/realize/tube_path.h"
#include "core/realize/tube_router.h"

namespace bcs {

namespace {

const std::vector<Vec3>& base_positions(const TubeRealization& r) { return r.base.verified.safe.mesh.positions(); }

void place_layer(const TubeRealization& r, const TubeLayout& layout, int l, std::vector<Vec3>& positions) {
  const std::vector<int>& base_vertex = r.base.verified.cover.base_vertex;
  const Eigen::Matrix3d R = layer_rotation(layout.layers[l]);
  for (int v : r.layer_vertices[l])
    positions[v] = apply_layer_transform(layout.layers[l], R, r.centre, base_positions(r)[base_vertex[v]]);
}

void place_station(const TubeRealization& r, const TubeLayout& layout, int i, std::vector<Vec3>& positions) {
  const StationShape& s = r.stations[i];
  const Eigen::Matrix3d R = layer_rotation(layout.stations[i]);
  for (size_t j = 0; j < s.vertices.size(); ++j)
    positions[s.vertices[j]] = apply_layer_transform(layout.stations[i], R, Vec3::Zero(), s.local[j]);
}

void place_tube(const TubeRealization& r, const TubeLayout& layout, int i, int l, std::vector<Vec3>& positions) {
  const TubeEnds ends = tube_ends(r.tubes[i], l, positions);
  sweep_tube(r.tubes[i], l, tube_control_points(ends, layout.tubes[i * r.N() + l]), positions);
}

// The crossing index follows the placed positions, once the routing has built one. A layer
// edit drops it instead (`keep` false): it moves a whole layer (half the triangles at N = 2),
// whose pairs cost more to count again than a station move that needs them
// (set_station_placement builds the index again then), and layer drags should not pay for it.
void follow_positions(TubeRealization& r, bool keep = true) {
  if (r.crossings.empty()) return;
  if (keep) r.crossings.update(r.realization.positions);
  else r.crossings = CrossingIndex();
}

void place_all(TubeRealization& r) {
  for (int l = 0; l < r.N(); ++l) place_layer(r, r.layout, l, r.realization.positions);
  for (int i = 0; i < r.components(); ++i) place_station(r, r.layout, i, r.realization.positions);
  for (int i = 0; i < r.components(); ++i)
    for (int l = 0; l < r.N(); ++l) place_tube(r, r.layout, i, l, r.realization.positions);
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

// One routing round: tubes that cross something get a via point at the middle of their path
// (if they have none) and their via points pushed away from what they cross, across the
// path. A station's own self-intersections (larger groups) are nothing a tube can route
// around and are left alone. False when no tube crosses anything (nothing was moved).
bool push_crossing_tubes(TubeRealization& r, const std::vector<std::pair<int, int>>& pairs) {
  const auto& tri = r.cover_mesh().triangles();
  std::vector<Vec3> away(r.tubes.size() * r.N(), Vec3::Zero());
  bool any = false;
  for (const auto& [a, b] : pairs)
    for (const auto& [x, y] : {std::pair(a, b), std::pair(b, a)}) {
      if (r.face_part[x] != RealizedPart::tube) continue;
      const Vec3 d = centroid(r.realization.positions, tri[x]) - centroid(r.realization.positions, tri[y]);
      away[r.face_component[x] * r.N() + r.face_layer[x]] += d.norm() > 0 ? d.normalized() : Vec3::UnitZ();
      any = true;
    }
  if (!any) return false;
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
    place_tube(r, r.layout, i, l, r.realization.positions);
  }
  return true;
}

// The parts as the router sees them: the layer faces' vertices (each a ball of the longest
// layer edge over sqrt 3, the farthest a face's point lies from its nearest corner), each
// station's ball, and each tube's ends in the frames that carry them.
TubeClearance clearance_of(const TubeRealization& r) {
  const SurfaceMesh& base = r.base.verified.safe.mesh;
  std::vector<char> on_layer(base.num_vertices(), 0);
  double longest = 0;
  for (int f = 0; f < base.num_faces(); ++f) {
    if (r.base.regions.face_part[f] != RealizedPart::layer) continue;
    const auto& t = base.triangle(f);
    for (int k = 0; k < 3; ++k) {
      on_layer[t[k]] = 1;
      longest = std::max(longest, (base.position(t[k]) - base.position(t[(k + 1) % 3])).norm());
    }
  }
  std::vector<Vec3> points;
  for (int v = 0; v < base.num_vertices(); ++v)
    if (on_layer[v]) points.push_back(base.position(v));
  std::vector<double> station_radius;
  std::vector<RestEnds> rest;
  const std::vector<Vec3>& colocated = r.cover_mesh().positions();
  std::vector<Vec3> in_frame = colocated;  // each station at home in its own frame
  for (const StationShape& s : r.stations) {
    double rho = 0;
    for (size_t j = 0; j < s.vertices.size(); ++j) in_frame[s.vertices[j]] = s.local[j], rho = std::max(rho, s.local[j].norm());
    station_radius.push_back(rho);
  }
  for (int i = 0; i < r.components(); ++i)
    for (int l = 0; l < r.N(); ++l) {
      const TubeEnds a = tube_ends(r.tubes[i], l, colocated), b = tube_ends(r.tubes[i], l, in_frame);
      rest.push_back({a.start, a.start_direction, a.start_radius, b.end, b.end_direction, b.end_radius});
    }
  return TubeClearance(r.N(), r.centre, points, longest / std::sqrt(3.0), std::move(station_radius), std::move(rest));
}

}  // namespace

TubeRealization start_tube_realization(TubeBase base) {
  TubeRealization r;
  r.base = std::move(base);
  const BranchedCover& cover = r.base.verified.cover;
  const SurfaceMesh& mesh = r.base.verified.safe.mesh;
  for (const TubeComponent& c : r.base.regions.components) {
    r.stations.push_back(docking_station(cover, mesh, c));
    r.tubes.push_back(tube_geometry(cover, mesh, c, r.base.tube_s, r.base.tube_theta));
  }
  classify(r);
  r.centre = bounds_of(mesh.positions()).centre;
  r.realization.mode = RealizationMode::tubes;
  r.realization.positions = cover.mesh.positions();
  LayoutInput in;
  in.N = cover.N;
  in.base_points = mesh.positions();
  in.hole_half_angle = station_hole_half_angle(cover.N);
  for (const TubeGeometry& g : r.tubes) in.openings.push_back(tube_ends(g, 0, r.realization.positions));
  r.layout = default_tube_layout(in);
  r.clearance = clearance_of(r);
  place_all(r);
  return r;
}

bool route_tubes_round(TubeRealization& r, int max_rounds) {
  r.crossings = CrossingIndex(r.realization.positions, r.cover_mesh().triangles());
  const std::vector<std::pair<int, int>>& pairs = r.crossings.pairs();
  r.self_intersections = r.crossings.count();
  if (pairs.empty() || r.routing_rounds >= max_rounds || !push_crossing_tubes(r, pairs)) return true;
  ++r.routing_rounds;
  return false;
}

TubeRealization realize_tubes(const SurfaceMesh& field_mesh, const RosyField& field, const std::vector<int>& k,
                              const TubeOptions& options) {
  TubeRealization r = start_tube_realization(build_tube_base(field_mesh, field, k, options));
  while (!route_tubes_round(r, options.routing_rounds)) {
  }
  return r;
}

void check_tube_layout(const TubeRealization& r, const TubeLayout& layout) {
  if (layout.layers.size() != static_cast<size_t>(r.N()) || layout.stations.size() != static_cast<size_t>(r.components()) ||
      layout.tubes.size() != static_cast<size_t>(r.N() * r.components()))
    throw CoverError("a tube layout for " + std::to_string(layout.layers.size()) + " layers and " +
                     std::to_string(layout.stations.size()) + " stations does not fit this realization (" +
                     std::to_string(r.N()) + " and " + std::to_string(r.components()) + ")");
  for (const LayerTransform& t : layout.layers) check_finite(t, "a layer's");
  for (const LayerTransform& t : layout.stations) check_finite(t, "a docking station's");
  for (const TubePath& p : layout.tubes) check_path(p);
}

namespace {
// The layout with station `component` at `placement` (kept out of the other stations and the
// layers) and its tubes and the tubes they block routed; false when the move makes a tube
// touch something that no route clears.
bool routed_with(const TubeRealization& r, TubeLayout& layout, int component, const LayerTransform& placement,
                 const std::vector<int>& touching_before) {
  layout.stations.at(component) = clamp_station(r.clearance, layout, component, placement);
  std::vector<int> own;
  for (int l = 0; l < r.N(); ++l) own.push_back(component * r.N() + l);
  for (int t : route_tubes(r.clearance, layout, own).touching)
    if (std::find(touching_before.begin(), touching_before.end(), t) == touching_before.end()) return false;
  return true;
}
}  // namespace

TubeLayout station_placed(const TubeRealization& r, TubeLayout layout, int component, const LayerTransform& placement,
                          std::string* note) {
  check_component(r, component);
  check_finite(placement, "a docking station's");
  if (note) note->clear();
  if (r.clearance.empty()) {
    layout.stations.at(component) = placement;
    return layout;
  }
  // Only what the move makes touch counts (the parts' models may touch where nothing crosses).
  const std::vector<int> touching_before = tubes_not_clear(r.clearance, layout, 0);
  // The models are sampled, so a route they call clear is checked on the placed triangles:
  // a move may not add a crossing (exact; only pairs with a moved triangle can change, so
  // only those are counted, and only until they outnumber those before). Found in
  // wasm, whose sines differ from glibc's in the last bits: torus-3-two-pairs' station 1
  // routed clear in the models with 3 crossings.
  // The index (crossing_index.h) has the placed triangles' tree and crossings, so a trial
  // costs the queries of the triangles it moves; a realization not routed yet gets one here.
  const std::vector<Vec3>& now = r.realization.positions;  // placed for r.layout
  std::optional<CrossingIndex> built;
  const CrossingIndex* index = nullptr;
  const auto adds_no_crossing = [&](const TubeLayout& trial) {
    if (!index) index = r.crossings.fits(now, r.cover_mesh().triangles()) ? &r.crossings : &built.emplace(now, r.cover_mesh().triangles());
    std::vector<Vec3> positions = now;
    place_tube_layout(r, r.layout, trial, positions);
    return !index->adds_crossings(positions);
  };
  const auto routes = [&](TubeLayout& trial, const LayerTransform& at) {
    return routed_with(r, trial, component, at, touching_before) && adds_no_crossing(trial);
  };
  TubeLayout out = layout;
  if (routes(out, placement)) {
    if (note && out.stations[component] != placement)
      *note = "docking station " + std::to_string(component) + " was kept clear of the other stations and the layers";
    return out;
  }
  // Stop short: the farthest place on the way (halving 6 times) whose tubes route clear.
  const LayerTransform from = layout.stations.at(component);
  double lo = 0, hi = 1;
  TubeLayout best;
  for (int k = 0; k < 6; ++k) {
    const double mid = 0.5 * (lo + hi);
    LayerTransform at = placement;
    for (int a = 0; a < 3; ++a) at.translate[a] = from.translate[a] + mid * (placement.translate[a] - from.translate[a]);
    TubeLayout trial = layout;
    if (routes(trial, at)) lo = mid, best = std::move(trial);
    else hi = mid;
  }
  if (lo == 0)
    throw CoverError("docking station " + std::to_string(component) +
                     " cannot move that way: no route keeps its tubes clear of the other parts; move it elsewhere");
  if (note)
    *note = "docking station " + std::to_string(component) + " stopped at " + std::to_string(static_cast<int>(100 * lo)) +
            "% of the way: no route keeps its tubes clear of the other parts farther";
  return best;
}

TubeLayout layer_placed(const TubeRealization& r, TubeLayout layout, int layer, const LayerTransform& placement) {
  check_layer(r, layer);
  check_finite(placement, "a layer's");
  // The via points of the layer's tubes move with it, so a route round the layer stays round it.
  const LayerTransform& old = layout.layers.at(layer);
  const Eigen::Matrix3d back = layer_rotation(old).transpose();
  const Vec3 old_t(old.translate[0], old.translate[1], old.translate[2]);
  for (int i = 0; i < r.components(); ++i)
    for (Vec3& v : layout.tubes.at(i * r.N() + layer).via)
      v = apply_layer_transform(placement, r.centre, r.centre + back * (v - r.centre - old_t) / old.scale);
  layout.layers[layer] = placement;
  return layout;
}

TubeLayout tube_routed(const TubeRealization& r, TubeLayout layout, int component, int layer, const TubePath& path) {
  check_component(r, component);
  check_layer(r, layer);
  check_path(path);
  layout.tubes.at(component * r.N() + layer) = path;
  return layout;
}

void place_tube_layout(const TubeRealization& r, const TubeLayout& before, const TubeLayout& after,
                       std::vector<Vec3>& positions) {
  check_tube_layout(r, after);
  check_tube_layout(r, before);
  if (positions.size() != r.realization.positions.size())
    throw InternalError("place_tube_layout: " + std::to_string(positions.size()) + " positions for " +
                        std::to_string(r.realization.positions.size()) + " cover vertices");
  const int N = r.N();
  std::vector<char> tube(after.tubes.size(), 0);
  for (int l = 0; l < N; ++l)
    if (before.layers[l] != after.layers[l]) {
      place_layer(r, after, l, positions);
      for (int i = 0; i < r.components(); ++i) tube[i * N + l] = 1;
    }
  for (int i = 0; i < r.components(); ++i)
    if (before.stations[i] != after.stations[i]) {
      place_station(r, after, i, positions);
      for (int l = 0; l < N; ++l) tube[i * N + l] = 1;
    }
  for (size_t t = 0; t < tube.size(); ++t)
    if (tube[t] || before.tubes[t] != after.tubes[t])
      place_tube(r, after, static_cast<int>(t) / N, static_cast<int>(t) % N, positions);
}

namespace {
void adopt_layout(TubeRealization& r, TubeLayout next) {
  const bool layer_moved = next.layers != r.layout.layers;
  place_tube_layout(r, r.layout, next, r.realization.positions);
  r.layout = std::move(next);
  follow_positions(r, !layer_moved);
}
}  // namespace

void set_station_placement(TubeRealization& r, int component, const LayerTransform& placement) {
  if (r.crossings.empty() && r.self_intersections >= 0)  // dropped by an edit that moved most of the mesh
    r.crossings = CrossingIndex(r.realization.positions, r.cover_mesh().triangles());
  adopt_layout(r, station_placed(r, r.layout, component, placement));
}

void move_station(TubeRealization& r, int component, const Vec3& position) {
  check_component(r, component);
  LayerTransform t = r.layout.stations[component];
  t.translate = {position.x(), position.y(), position.z()};
  set_station_placement(r, component, t);
}

void set_layer_placement(TubeRealization& r, int layer, const LayerTransform& placement) {
  adopt_layout(r, layer_placed(r, r.layout, layer, placement));
}

void set_tube_path(TubeRealization& r, int component, int layer, const TubePath& path) {
  adopt_layout(r, tube_routed(r, r.layout, component, layer, path));
}

void reroute_tube(TubeRealization& r, int component, int layer, const std::vector<Vec3>& stroke) {
  check_component(r, component);
  check_layer(r, layer);
  TubePath p = r.layout.tubes[component * r.N() + layer];
  p.via = filter_stroke(stroke);
  set_tube_path(r, component, layer, p);
}

void set_tube_layout(TubeRealization& r, const TubeLayout& layout) {
  check_tube_layout(r, layout);
  r.layout = layout;
  place_all(r);
  follow_positions(r);
}

SurfaceMesh realized_mesh(const TubeRealization& r) {
  SurfaceMesh m = r.cover_mesh();
  m.positions() = r.realization.positions;
  return m;
}

}  // namespace bcs
