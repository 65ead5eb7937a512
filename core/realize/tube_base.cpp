#include "core/realize/tube_base.h"

#include <algorithm>
#include <complex>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "core/common/error.h"
#include "core/common/stopwatch.h"
#include "core/cover/rearrange_cut_graph.h"
#include "core/field/face_frames.h"
#include "core/field/holonomy.h"
#include "core/field/singularities.h"
#include "core/field/transport.h"
#include "core/mesh/geometry.h"
#include "core/mesh/split_edges.h"
#include "core/realize/edge_distances.h"
#include "core/realize/tube_chart.h"
#include "core/realize/tube_levels.h"

namespace bcs {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kMaxFitRounds = 10;
constexpr double kStationShare = 0.45;  // a station's radius over its opening's
// A rim passes through a vertex within this share of the opening radius of it, so no tube
// vertex sits just off a rim (where the tube's first ring could not clear the layer).
constexpr double kRimSnap = 0.04;

EdgeMatching matching_of(const SafeBase& b) {
  return principal_matching(b.mesh, edge_transport(b.mesh, face_frames(b.mesh)), b.field);
}

int edge_between(const SurfaceMesh& m, int a, int b) {
  for (int h : m.outgoing_halfedges(a))
    if (m.head(h) == b) return m.edge(h);
  throw InternalError("refinement lost the edge between vertices " + std::to_string(a) + " and " + std::to_string(b));
}

// The working base: the safe base refined (geometry only: the field is carried once at the
// end, every sub-face from the safe-base face it lies in), and the components on it.
struct Working {
  SurfaceMesh mesh;
  std::vector<int> parent;  // per face: the face of the safe base it lies in
  TubeRegions regions;
  bool regions_fixed = false;  // once chosen, refinement hands them down to sub-faces
  std::vector<double> s, theta;  // per vertex: the annulus charts, once the annuli are sliced
  int rounds = 0;
};

void hand_down_regions(TubeRegions& r, const std::vector<int>& parent_face) {
  std::vector<RealizedPart> part(parent_face.size());
  std::vector<int> comp(parent_face.size());
  for (TubeComponent& c : r.components) c.station_faces.clear(), c.tube_faces.clear();
  for (size_t f = 0; f < parent_face.size(); ++f) {
    part[f] = r.face_part[parent_face[f]];
    comp[f] = r.face_component[parent_face[f]];
    if (comp[f] >= 0) {
      TubeComponent& c = r.components[comp[f]];
      (part[f] == RealizedPart::station ? c.station_faces : c.tube_faces).push_back(static_cast<int>(f));
    }
  }
  r.face_part = std::move(part);
  r.face_component = std::move(comp);
}

// Takes a refinement of w.mesh (sub-faces in their parent faces, old vertex ids kept): the
// components' essential edges pass to their halves (`midpoint` per coarse edge, or none when
// no essential edge was cut) and the regions, once fixed, to the sub-faces.
void adopt(Working& w, TriangleSoup soup, std::vector<int> parent_face, const std::vector<int>* midpoint, int max_faces) {
  if (static_cast<int>(soup.triangles.size()) > max_faces)
    throw CoverError("the tube realization needs more than " + std::to_string(max_faces) +
                     " faces to fit its disks: move the singularities of a group closer together or use the laplacian, "
                     "stacked or colocated realization");
  SurfaceMesh fine = SurfaceMesh::from_soup(soup);
  for (TubeComponent& c : w.regions.components) {
    std::vector<int> halves;
    for (int e : c.edges) {
      const int h = w.mesh.edge_halfedge(e), a = w.mesh.tail(h), b = w.mesh.head(h), m = midpoint ? (*midpoint)[e] : -1;
      if (m < 0) {
        halves.push_back(edge_between(fine, a, b));
      } else {
        halves.push_back(edge_between(fine, a, m));
        halves.push_back(edge_between(fine, m, b));
      }
    }
    c.edges = std::move(halves);
  }
  if (w.regions_fixed) hand_down_regions(w.regions, parent_face);
  for (int& p : parent_face) p = w.parent[p];
  w.parent = std::move(parent_face);
  w.mesh = std::move(fine);
  ++w.rounds;
}

void refine(Working& w, const std::vector<int>& edges, int max_faces) {
  EdgeSplitResult split = split_edges(w.mesh, edges);
  adopt(w, std::move(split.soup), std::move(split.parent_face), &split.midpoint, max_faces);
}

// The components of the rearranged essential cut graph on the safe base.
std::vector<TubeComponent> arranged_components(const SafeBase& b, const std::vector<std::vector<int>>& groups) {
  const CutGraphArrangement a = rearrange_cut_graph(b.mesh, matching_of(b), b.k, groups.empty() ? nullptr : &groups);
  std::vector<char> on_path(b.mesh.num_edges(), 0);
  for (int e : a.path_edges) on_path[e] = 1;
  bool extra = false;
  for (int e = 0; e < b.mesh.num_edges(); ++e) extra = extra || (a.cut.layer_gap[e] != 0 && !on_path[e]);
  if (extra)
    throw CoverError("the field turns the layers around a handle away from the singularities (its generator holonomy is not "
                     "trivial): the tube realization needs it trivial; set the holonomies to those tube_holonomy gives, or "
                     "use the laplacian, stacked or colocated realization");
  std::vector<int> comp;
  essential_components(b.mesh, a.cut, comp);
  std::vector<TubeComponent> out(a.groups.size());
  for (size_t g = 0; g < a.groups.size(); ++g) {
    out[g].singular = a.groups[g];
    const int id = comp[a.groups[g][0]];
    for (int e : a.path_edges)
      if (comp[b.mesh.tail(b.mesh.edge_halfedge(e))] == id) out[g].edges.push_back(e);
  }
  return out;
}

struct Radii {
  std::vector<std::vector<double>> distance;
  std::vector<double> station, opening;
  std::vector<char> coarse;  // per component: its disks have too few rings
};

// Radii per component from the distances to the others (openings keep 20% of the gap between
// them free) and the component's own length; a component whose edges inside its opening are
// too long on average for the rings wanted is marked coarse.
Radii choose_radii(const Working& w, const std::vector<double>& shrink, const TubeOptions& o) {
  const SurfaceMesh& m = w.mesh;
  const auto& comps = w.regions.components;
  const int n = static_cast<int>(comps.size());
  const double diag = bounding_box_diagonal(m.positions());
  const std::vector<double> lengths = halfedge_lengths(m);
  Radii r;
  r.station.resize(n);
  r.opening.resize(n);
  r.coarse.assign(n, 0);
  for (int i = 0; i < n; ++i) {
    double length = 0;
    for (int e : comps[i].edges) length += halfedge_vector(m, m.edge_halfedge(e)).norm();
    r.opening[i] = std::min(std::max(0.08 * diag, 1.2 * length), 0.15 * diag);  // at most; distances needed to 2.5 x
    r.distance.push_back(edge_distances(m, lengths, component_core(m, comps[i]), 2.5 * r.opening[i]));
  }
  for (int i = 0; i < n; ++i) {
    double sep = kInf;
    for (int j = 0; j < n; ++j)
      if (j != i)
        for (int v : component_core(m, comps[j])) sep = std::min(sep, r.distance[i][v]);
    r.opening[i] = shrink[i] * std::min(0.4 * sep, r.opening[i]);
    r.station[i] = kStationShare * r.opening[i];
    double sum = 0;  // the mean edge length inside the opening: its rings are distance / that
    int count = 0;
    for (int e = 0; e < m.num_edges(); ++e) {
      const int h = m.edge_halfedge(e);
      if (std::max(r.distance[i][m.tail(h)], r.distance[i][m.head(h)]) < r.opening[i]) {
        sum += halfedge_vector(m, h).norm();
        ++count;
      }
    }
    const double typical = count > 0 ? sum / count : kInf;
    r.coarse[i] = typical * o.station_rings > r.station[i] || typical * o.opening_rings > r.opening[i] - r.station[i];

  }
  return r;
}

// Every edge of the faces with a vertex within `reach` of component i.
std::vector<int> edges_near(const SurfaceMesh& m, const std::vector<double>& distance, double reach) {
  std::vector<char> take(m.num_edges(), 0);
  for (int f = 0; f < m.num_faces(); ++f) {
    double near = kInf;
    for (int v : m.triangle(f)) near = std::min(near, distance[v]);
    if (near < reach)
      for (int c = 0; c < 3; ++c) take[m.edge(SurfaceMesh::halfedge(f, c))] = 1;
  }
  std::vector<int> out;
  for (int e = 0; e < m.num_edges(); ++e)
    if (take[e]) out.push_back(e);
  return out;
}

// Phase 1: choose the disks by distance, refining around coarse components and shrinking
// the disks of a component whose regions are not a disk and an annulus, until they fit.
Radii fit_regions(Working& w, const TubeOptions& o) {
  std::vector<double> shrink(w.regions.components.size(), 1.0);
  for (int round = 0;; ++round) {
    Radii r = choose_radii(w, shrink, o);
    regions_by_distance(w.mesh, r.distance, r.station, r.opening, w.regions);
    const RegionProblem problem = region_problem(w.mesh, w.regions);
    const bool coarse = std::find(r.coarse.begin(), r.coarse.end(), 1) != r.coarse.end();
    if (!coarse && problem.why.empty()) return r;
    if (round == kMaxFitRounds) {
      const int which = problem.why.empty() ? static_cast<int>(std::find(r.coarse.begin(), r.coarse.end(), 1) - r.coarse.begin())
                                            : problem.component;
      throw CoverError("the tube realization found no disk around component " + std::to_string(which + 1) + " (" +
                       (problem.why.empty() ? "its mesh stays too coarse" : problem.why) +
                       "): move its singularities closer together or away from the others");
    }
    if (!problem.why.empty() && !r.coarse[problem.component]) shrink[problem.component] *= 0.75;
    std::vector<int> edges;
    for (size_t i = 0; i < r.coarse.size(); ++i) {
      if (!r.coarse[i]) continue;
      const std::vector<int> near = edges_near(w.mesh, r.distance[i], 1.3 * r.opening[i]);
      edges.insert(edges.end(), near.begin(), near.end());
    }
    if (!edges.empty()) refine(w, edges, o.max_faces);
  }
}

// Phase 1b: the openings' rims moved from a zigzag of edges onto level lines of the distance
// (the faces they cross are sliced; tube_levels.h), kept only if the regions still fit. A
// station's rim is left as it is: its chart puts it on a circle anyway, and slivers in a
// station's disk would bend badly in its embedding.
// u = the smallest distance to a component over its opening radius; near a rim only one
// component is that close, since openings keep a fifth of the gap between them free.
void smooth_rims(Working& w, const Radii& r, int max_faces) {
  const int nv = w.mesh.num_vertices(), n = static_cast<int>(r.opening.size());
  std::vector<double> u(nv, std::numeric_limits<double>::quiet_NaN());
  std::vector<int> owner(nv, -1);
  for (int i = 0; i < n; ++i)
    for (int v = 0; v < nv; ++v) {
      const double x = r.distance[i][v] / r.opening[i];
      if (x < 1.5 && !(x >= u[v])) u[v] = x, owner[v] = i;
    }
  LevelSlicing cut = slice_at_levels(w.mesh, u, {1.0}, kRimSnap);  // a station's rim may zigzag
  for (const LevelSlicing::Cut& c : cut.cuts) owner.push_back(owner[c.a]);
  Working sliced = w;
  adopt(sliced, std::move(cut.soup), std::move(cut.parent_face), nullptr, max_faces);
  std::vector<std::vector<double>> distance(n, std::vector<double>(sliced.mesh.num_vertices(), kInf));
  for (int v = 0; v < sliced.mesh.num_vertices(); ++v)
    if (owner[v] >= 0) distance[owner[v]][v] = cut.value[v] * r.opening[owner[v]];
  std::vector<double> station(n), opening(n);
  for (int i = 0; i < n; ++i) station[i] = r.station[i] + kRimSnap * r.opening[i], opening[i] = r.opening[i] * (1 + kRimSnap);
  regions_by_distance(sliced.mesh, distance, station, opening, sliced.regions);
  if (region_problem(sliced.mesh, sliced.regions).why.empty()) w = std::move(sliced);
  w.regions_fixed = true;
}

// Phase 2: each annulus charted and sliced into tube_rings rings (tube_levels.h); the charts
// are kept for the tubes.
void slice_annuli(Working& w, const TubeOptions& o) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> s(w.mesh.num_vertices(), nan), theta(w.mesh.num_vertices(), nan);
  for (const TubeComponent& c : w.regions.components) {
    const FacePatch annulus = extract_faces(w.mesh, c.tube_faces);
    std::vector<char> in_station(w.mesh.num_vertices(), 0), outer(annulus.vertex.size(), 0);
    for (int f : c.station_faces)
      for (int v : w.mesh.triangle(f)) in_station[v] = 1;
    for (size_t v = 0; v < annulus.vertex.size(); ++v) outer[v] = !in_station[annulus.vertex[v]];
    const AnnulusChart chart = annulus_chart(annulus.mesh, outer);
    for (size_t v = 0; v < annulus.vertex.size(); ++v) {
      s[annulus.vertex[v]] = chart.s[v];
      theta[annulus.vertex[v]] = chart.theta[v];
    }
  }
  LevelSlicing cut = slice_at_levels(w.mesh, s, ring_levels(o.tube_rings));
  for (const LevelSlicing::Cut& c : cut.cuts) {  // theta along the edge, the short way across the seam
    const double th = theta[c.a] + c.t * std::remainder(theta[c.b] - theta[c.a], 2 * std::numbers::pi);
    theta.push_back(th - 2 * std::numbers::pi * std::floor(th / (2 * std::numbers::pi)));
  }
  adopt(w, std::move(cut.soup), std::move(cut.parent_face), nullptr, o.max_faces);
  w.s = std::move(cut.value);
  w.theta = std::move(theta);
}

// Phase 3: a pair station's face whose image under log zeta, zeta = (z - a) / (z - b) in its
// disk's chart z, comes out inside out (a sliver of the chart near a singularity) would fold
// on the station's sphere: its edges inside the disk are split (a station's rim stays as it
// is, so the tubes are not touched), at most a few times.
bool folds_under_log(const Eigen::Vector2d (&z)[3], const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  std::complex<double> q[3];
  for (int k = 0; k < 3; ++k) {
    q[k] = std::log(std::complex<double>(z[k].x() - a.x(), z[k].y() - a.y()) / std::complex<double>(z[k].x() - b.x(), z[k].y() - b.y()));
    if (k > 0) q[k].imag(q[0].imag() + std::remainder(q[k].imag() - q[0].imag(), 2 * std::numbers::pi));
  }
  return std::imag(std::conj(q[1] - q[0]) * (q[2] - q[0])) <= 0;
}

void refine_stations(Working& w, const TubeOptions& o) {
  for (int round = 0; round < 4; ++round) {
    std::vector<int> edges;
    for (const TubeComponent& c : w.regions.components) {
      if (c.singular.size() != 2) continue;
      const FacePatch disk = extract_faces(w.mesh, c.station_faces);
      const std::vector<Eigen::Vector2d> chart = disk_chart(disk.mesh);
      const int la = disk.local_vertex[c.singular[0]], lb = disk.local_vertex[c.singular[1]];
      for (int f = 0; f < disk.mesh.num_faces(); ++f) {
        const auto& t = disk.mesh.triangle(f);
        if (std::count(t.begin(), t.end(), la) || std::count(t.begin(), t.end(), lb)) continue;
        const Eigen::Vector2d z[3] = {chart[t[0]], chart[t[1]], chart[t[2]]};
        if (!folds_under_log(z, chart[la], chart[lb])) continue;
        for (int k = 0; k < 3; ++k)
          if (!disk.mesh.is_boundary_halfedge(SurfaceMesh::halfedge(f, k)))
            edges.push_back(w.mesh.edge(SurfaceMesh::halfedge(disk.face[f], k)));
      }
    }
    if (edges.empty()) return;
    refine(w, edges, o.max_faces);
    w.s.resize(w.mesh.num_vertices(), std::numeric_limits<double>::quiet_NaN());  // new vertices are in stations
    w.theta.resize(w.mesh.num_vertices(), std::numeric_limits<double>::quiet_NaN());
  }
}

}  // namespace

std::vector<int> tube_holonomy(const SurfaceMesh& mesh, const RosyField& field, const std::vector<int>& k,
                               const std::vector<DualLoop>& generators, const std::vector<std::vector<int>>& groups) {
  const int N = field.N;
  std::vector<int> out(generators.size(), 0);
  if (N == 1) return out;
  check_tube_singularities(N, k);
  const EdgeMatching matching = principal_matching(mesh, edge_transport(mesh, face_frames(mesh)), field);
  const CutGraphArrangement a = rearrange_cut_graph(mesh, matching, k, groups.empty() ? nullptr : &groups);
  // A loop that crosses path edge e from left to right (of its canonical halfedge p) differs
  // from one that goes round the end of the path instead by a loop round the part of the
  // group's tree beyond e (on head(p)'s side), whose shift is the sum of k there.
  std::vector<char> on_path(mesh.num_edges(), 0);
  for (int e : a.path_edges) on_path[e] = 1;
  std::vector<int> beyond(mesh.num_edges(), 0);
  for (int e : a.path_edges) {
    std::vector<int> stack = {mesh.head(mesh.edge_halfedge(e))};
    std::vector<char> seen(mesh.num_vertices(), 0);
    seen[stack[0]] = 1;
    while (!stack.empty()) {
      const int v = stack.back();
      stack.pop_back();
      beyond[e] += k[v];
      for (int h : mesh.outgoing_halfedges(v))
        if (on_path[mesh.edge(h)] && mesh.edge(h) != e && !seen[mesh.head(h)]) {
          seen[mesh.head(h)] = 1;
          stack.push_back(mesh.head(h));
        }
    }
  }
  for (size_t i = 0; i < generators.size(); ++i) {
    long long shift = 0;
    for (int h : generators[i].halfedges) {
      const int e = mesh.edge(h);
      if (on_path[e]) shift += (mesh.edge_halfedge(e) == h ? 1 : -1) * beyond[e];
    }
    out[i] = static_cast<int>(((shift % N) + N) % N);
  }
  return out;
}

void check_tube_singularities(int N, const std::vector<int>& k) {
  for (size_t v = 0; v < k.size(); ++v)
    if (std::abs(k[v]) > 1)
      throw CoverError("vertex " + std::to_string(v) + " has index " + index_string(k[v], N) +
                       ": the tube realization joins first-order singularities only (index +-1/N); use the laplacian, "
                       "stacked or colocated realization");
}

TubeBaseBuild refine_tube_base(const SurfaceMesh& field_mesh, const RosyField& field, const std::vector<int>& k,
                               const TubeOptions& options) {
  check_tube_singularities(field.N, k);
  const SafeBase safe = split_singular_edges(field_mesh, field, k);
  Working w;
  w.mesh = safe.mesh;
  w.parent.resize(safe.mesh.num_faces());
  for (int f = 0; f < safe.mesh.num_faces(); ++f) w.parent[f] = f;
  if (field.N > 1) {
    w.regions.components = arranged_components(safe, options.groups);
    smooth_rims(w, fit_regions(w, options), options.max_faces);
    slice_annuli(w, options);
    refine_stations(w, options);
  } else {
    regions_by_distance(w.mesh, {}, {}, {}, w.regions);
  }
  TubeBaseBuild out;
  CoverBuild& b = out.cover;
  VerifiedCover& v = b.result;  // what the cover pipeline's steps fill
  const auto t0 = std::chrono::steady_clock::now();
  if (w.rounds == 0) {
    v.safe = safe;
  } else {
    EdgeSplitResult all;  // the whole refinement as one split of the safe base
    all.soup = w.mesh.to_soup();
    all.parent_face = w.parent;
    all.vertices_added = w.mesh.num_vertices() - safe.mesh.num_vertices();
    all.faces_added = w.mesh.num_faces() - safe.mesh.num_faces();
    v.safe = carry_field_to_split(safe.mesh, safe.field, safe.k, all, "refining the base for the tubes");
    for (int& p : v.safe.parent_face) p = safe.parent_face[p];
    v.safe.faces_added += safe.faces_added;
    v.safe.vertices_added += safe.vertices_added;
    v.safe.edges_split = safe.edges_split;
  }
  check_cover_memory(field.N, v.safe.mesh.num_faces(), kDefaultCoverMemoryLimitMB);
  b.matching = matching_of(v.safe);
  const SurfaceMesh& m = v.safe.mesh;
  std::vector<char> keep(m.num_edges(), 0);
  for (const TubeComponent& c : w.regions.components)
    for (int e : c.edges) keep[e] = 1;
  v.cut = grow_cut_graph(m, b.matching, v.safe.k, -1, &keep);
  for (int e = 0; e < m.num_edges(); ++e)
    if (v.cut.layer_gap[e] != 0 && !keep[e])
      throw InternalError("the tube base has an essential edge outside its components' paths (edge " + std::to_string(e) + ")");
  v.cover = build_cover(m, v.cut, v.safe.k);
  v.build_ms = ms_since(t0);
  out.regions = std::move(w.regions);
  out.tube_s = std::move(w.s);
  out.tube_theta = std::move(w.theta);
  out.refine_rounds = w.rounds;
  return out;
}

TubeBase finish_tube_base(TubeBaseBuild&& b) {
  if (b.cover.check || b.cover.result.report.faces != b.cover.result.cover.mesh.num_faces())
    throw InternalError("finish_tube_base: the tube base's cover was not verified");
  TubeBase out;
  out.verified = std::move(b.cover.result);
  out.regions = std::move(b.regions);
  out.tube_s = std::move(b.tube_s);
  out.tube_theta = std::move(b.tube_theta);
  out.refine_rounds = b.refine_rounds;
  return out;
}

TubeBase build_tube_base(const SurfaceMesh& field_mesh, const RosyField& field, const std::vector<int>& k,
                         const TubeOptions& options) {
  TubeBaseBuild b = refine_tube_base(field_mesh, field, k, options);
  cover_verify_structure_step(b.cover);
  cover_verify_lifted_step(b.cover);
  return finish_tube_base(std::move(b));
}

}  // namespace bcs
