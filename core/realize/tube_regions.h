#pragma once
// Where the tube realization cuts its base (paper 4.2.2): around each component of the
// rearranged essential cut graph a disk D_i (the preimage is its docking station) inside a
// larger disk D'_i; the annulus D'_i minus D_i lifts to the component's N tubes, the rest of
// the base to the N layers. With trivial generator holonomy every essential edge lies inside
// some D_i, so the annulus and the rest lift to N separate copies each.
#include <string>
#include <vector>

#include "core/mesh/surface_mesh.h"
#include "core/realize/realization.h"

namespace bcs {

struct TubeComponent {
  std::vector<int> singular;       // its singular vertices (the group)
  std::vector<int> edges;          // its essential edges (the group's paths)
  std::vector<int> station_faces;  // D_i
  std::vector<int> tube_faces;     // D'_i minus D_i
};

// The vertices of a component's essential edges (its singular vertices among them), sorted.
std::vector<int> component_core(const SurfaceMesh& mesh, const TubeComponent& c);

struct TubeRegions {
  std::vector<TubeComponent> components;
  std::vector<RealizedPart> face_part;  // per base face
  std::vector<int> face_component;      // per base face, -1 on layer faces
};

// Fills the face sets and per-face arrays of `regions` from distances to each component's
// core: D_i = faces whose three vertices lie within station_radius[i], D'_i within
// opening_radius[i]. `distance[i]`: per vertex (edge_distances.h from component i's core).
void regions_by_distance(const SurfaceMesh& mesh, const std::vector<std::vector<double>>& distance,
                         const std::vector<double>& station_radius, const std::vector<double>& opening_radius,
                         TubeRegions& regions);

// The first reason the regions do not fit the construction, "" when they do: each D_i a disk
// holding its essential edges and singular vertices away from its rim, each annulus an
// annulus, and no two D'_i sharing a vertex. `component` says whose region failed.
struct RegionProblem {
  int component = -1;
  std::string why;
};
RegionProblem region_problem(const SurfaceMesh& mesh, const TubeRegions& regions);

}  // namespace bcs
